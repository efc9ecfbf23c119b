# expect: the case file is empty
# nothing but comments

# here
