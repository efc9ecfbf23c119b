# expect: test 2 needs crash.standard_yaw
crash: {standard: 14cfr25.562-test2}
