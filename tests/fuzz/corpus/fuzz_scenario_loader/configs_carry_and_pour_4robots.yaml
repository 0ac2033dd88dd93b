# Four robots on carry_and_pour: two to three carry the table together.
scenario: four_robots_carry_and_pour
task: carry_and_pour.yaml
robots:
  - {id: r1}
  - {id: r2}
  - {id: r3}
  - {id: r4}
world:
  predicates: {table_placed: false, cups_placed: false, cup_held: false}
clock: {kind: virtual}
seed: 1
