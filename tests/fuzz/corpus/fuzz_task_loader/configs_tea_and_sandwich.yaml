# The UNR tea-and-sandwich task of the paper's experiments:
#   AND(THEN(cup, AND(sugar, tea)), THEN(left_bread, OR(meat, lettuce), right_bread))
# Make tea (cup first, then sugar and tea in any order) and a sandwich (bread, a filling —
# meat or lettuce, whichever can be had — and bread on top), in any order or at once.
task: tea_and_sandwich
tree: "(cup THEN (sugar AND tea)) AND (left_bread THEN (meat OR lettuce) THEN right_bread)"
goals:
  "0": serve
  "0.0": make_tea
  "0.0.1": sweeten_and_brew
  "0.1": make_sandwich
  "0.1.1": filling
defaults: {duration: 2}
behaviors:
  cup:        {duration: 4, effects: [cup_on_table], object: cup}
  sugar:      {duration: 2, preconditions: [cup_on_table], object: sugar}
  tea:        {duration: 3, preconditions: [cup_on_table], object: teapot}
  left_bread: {duration: 2, effects: [bread_down], object: bread}
  meat:       {duration: 3, preconditions: [bread_down, meat_in_fridge], object: fridge}
  lettuce:    {duration: 2, preconditions: [bread_down], object: fridge}
  right_bread: {duration: 2, object: bread}
