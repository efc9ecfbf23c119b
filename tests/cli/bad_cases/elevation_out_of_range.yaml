# expect: crash.pulse.direction.elevation: must be at most
crash: {pulse: {direction: {elevation: 100 deg}}}
