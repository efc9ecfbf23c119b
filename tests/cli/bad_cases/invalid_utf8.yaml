# expect: 2:9: the file is not UTF-8 text: invalid byte 0xFF
name: seÿat
