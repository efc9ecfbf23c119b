# expect: crash.pulse.peak: is set by crash.standard
crash:
  standard: 14cfr25.562-test1
  pulse: {peak: 16 g}
