# A joint behavior and a WHILE: carrying the table takes two robots (up to three help),
# then one robot pours while another keeps holding the cup.
#   (carry_table THEN place_cups) THEN (pour WHILE hold_cup)
task: carry_and_pour
tree: "carry_table THEN place_cups THEN (pour WHILE hold_cup)"
goals: {"0": serve_drinks, "0.2": pour_safely}
behaviors:
  carry_table: {duration: 6, collaboration: joint, min_agents: 2, max_agents: 3, effects: [table_placed]}
  place_cups:  {duration: 2, preconditions: [table_placed], effects: [cups_placed]}
  pour:        {duration: 3, preconditions: [cups_placed], resources: [right_arm]}
  hold_cup:    {kind: maintain, condition: cup_held, duration: 1, resources: [left_arm]}
