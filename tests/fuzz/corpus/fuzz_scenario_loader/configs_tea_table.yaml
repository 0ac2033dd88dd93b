# A tea table set by a human and a robot together. The robot carries (it has a tray);
# only the human can pour and arrange flowers; either can lay the cloth and the cups.
#   lay_cloth THEN ((fetch_cups AND fetch_teapot AND (flowers OR napkins)) THEN pour)
scenario: human_and_robot_tea_table
task:
  task: tea_table
  tree: "lay_cloth THEN ((fetch_cups AND fetch_teapot AND (flowers OR napkins)) THEN pour)"
  goals: {"0": set_tea_table, "0.1.0": bring_things}
  behaviors:
    lay_cloth:    {duration: 3, effects: [cloth_on_table]}
    fetch_cups:   {duration: 4, capabilities: [carry], preconditions: [cloth_on_table], object: cupboard}
    fetch_teapot: {duration: 3, capabilities: [carry], preconditions: [cloth_on_table], object: kitchen}
    flowers:      {duration: 2, capabilities: [arrange], object: garden}
    napkins:      {duration: 1, capabilities: [carry], object: cupboard}
    pour:         {duration: 2, capabilities: [pour]}
robots:
  - {id: human, kind: human, capabilities: [carry, arrange, pour], position: [0, 0], speed: 0.8}
  - {id: robot, kind: robot, capabilities: [carry], position: [4, 0], speed: 1.0}
world:
  predicates: {cloth_on_table: false}
  objects: {cupboard: [5, 1], kitchen: [6, -2], garden: [-4, 3]}
clock: {kind: virtual}
seed: 1
