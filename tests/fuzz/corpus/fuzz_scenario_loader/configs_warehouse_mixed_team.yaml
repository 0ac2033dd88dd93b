# A heterogeneous team in a warehouse: a drone scans, ground robots with arms pick, a
# forklift lifts pallets; the nearest able robot takes each job (suitability by distance).
#   (scan_a AND scan_b) THEN ((pick_a AND pick_b) AND lift_pallet) THEN report
scenario: mixed_warehouse_team
task:
  task: warehouse
  tree: "(scan_a AND scan_b) THEN ((pick_a AND pick_b) AND lift_pallet) THEN report"
  goals: {"0": restock, "0.0": survey, "0.1": move_goods}
  behaviors:
    scan_a:      {duration: 2, capabilities: [camera], object: aisle_a, effects: [a_scanned]}
    scan_b:      {duration: 2, capabilities: [camera], object: aisle_b, effects: [b_scanned]}
    pick_a:      {duration: 4, capabilities: [arm], object: aisle_a, preconditions: [a_scanned]}
    pick_b:      {duration: 4, capabilities: [arm], object: aisle_b, preconditions: [b_scanned]}
    lift_pallet: {duration: 5, capabilities: [forks], object: dock}
    report:      {duration: 1}
robots:
  - {id: drone, capabilities: [camera], position: [0, 0], speed: 2.0}
  - {id: arm1, capabilities: [arm], position: [1, 5]}
  - {id: arm2, capabilities: [arm], position: [9, 5]}
  - {id: forklift, capabilities: [forks], position: [5, -3]}
world:
  predicates: {a_scanned: false, b_scanned: false}
  objects: {aisle_a: [0, 5], aisle_b: [10, 5], dock: [5, -4]}
clock: {kind: virtual}
seed: 1
