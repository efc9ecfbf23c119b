# expect: crash.initial_velocity.w: unknown component
crash: {initial_velocity: {x: 1, y: 0, w: 0}}
