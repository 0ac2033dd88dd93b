# A maintenance behavior paused while it makes its condition starts again, its whole duration,
# when resumed (§6 "Paused, it stops restoring"; QUESTIONS.md Q5a). hold_in makes h_in from 1;
# at 1.5 h_out is lost: hold_in is paused; hold_out restores h_out 1.5–2.5; hold_in makes h_in
# again 2.5–4.5; x 4.5–5.5.
scenario: paused_maintain_restarts
task:
  task: paused_maintain_restarts
  tree: "(x WHILE hold_in) WHILE hold_out"
  behaviors:
    x: {duration: 1}
    hold_in: {kind: maintain, condition: h_in, duration: 2, resources: [left_arm]}
    hold_out: {kind: maintain, condition: h_out, duration: 1, resources: [right_arm]}
robots:
  - {id: r1}
events:
  - {at: 1.5, set: {h_out: false}}
clock: {kind: virtual}
seed: 1
