# Four robot processes on a task that keeps all of them busy for several seconds: the team of
# the fault trials (`teamtree chaos configs/team_chaos_4robots.yaml --trials 100 --kind kill`,
# bench/chaos_trials.sh; README "Faults, measured"). 18 behaviors under THEN, AND, OR and one
# WHILE; about 40 world seconds of work, a lower bound of 12 s for four robots; at speed 2 a
# trial takes about 10 s of wall time. Ports: the world on 27500, robot rN on 27500 + N.
#   (survey THEN (pick_a AND pick_b AND pick_c) THEN pack)
#   AND ((fetch_near OR fetch_far) THEN (weld_1 AND weld_2) THEN inspect)
#   AND (clean_1 AND clean_2 AND (paint_fast OR paint_slow))
#   AND (lift THEN (pour WHILE steady) THEN wipe)
team: chaos_quad
task:
  task: chaos_workshop
  tree: "(survey THEN (pick_a AND pick_b AND pick_c) THEN pack) AND ((fetch_near OR fetch_far) THEN (weld_1 AND weld_2) THEN inspect) AND (clean_1 AND clean_2 AND (paint_fast OR paint_slow)) AND (lift THEN (pour WHILE steady) THEN wipe)"
  goals: {"0": workshop, "0.0": picking, "0.1": welding, "0.2": cleaning, "0.3": pouring, "0.3.1": pour_steady}
  defaults: {duration: 2}
  behaviors:
    survey:     {duration: 2}
    pick_a:     {duration: 3}
    pick_b:     {duration: 3}
    pick_c:     {duration: 3}
    pack:       {duration: 2}
    fetch_near: {duration: 2}
    fetch_far:  {duration: 4}
    weld_1:     {duration: 3}
    weld_2:     {duration: 3}
    inspect:    {duration: 2}
    clean_1:    {duration: 3}
    clean_2:    {duration: 3}
    paint_fast: {duration: 2}
    paint_slow: {duration: 5}
    lift:       {duration: 2}
    pour:       {duration: 4, resources: [hand]}
    steady:     {kind: maintain, condition: level_steady, duration: 1, resources: [base]}
    wipe:       {duration: 2}
robots:
  - {id: r1}
  - {id: r2}
  - {id: r3}
  - {id: r4}
world:
  host: 127.0.0.1
  port: 27500
  predicates: {level_steady: false}
clock: {kind: real, speed: 2}
seed: 1
