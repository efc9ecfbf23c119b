# expect: crash.standard_yaw: applies to test 2 only
crash: {standard: 14cfr27.562-test1, standard_yaw: left}
