# Sixteen robot processes on one machine, a random task of about 100 nodes (the stress run of
# the README): teamtree launch configs/team_16_processes.yaml --robots 16
# With --robots N the team is N identical robots r01…rN on ports 27300 + 1 + rank.
team: sixteen
task:
  task: random_100
  tree: "(AND (AND (THEN s1 s2 s3) (AND s4 s5 s6 s7) (THEN (THEN s8 s9 s10) (OR s11 s12)) (OR s13 s14 s15 s16)) (THEN (AND (AND s17 s18 s19) (AND s20 s21)) (OR (THEN s22 s23) (OR s24 s25)) (AND (THEN s26 s27) (AND s28 s29)) (AND s30 s31 s32)) (AND (AND (AND s33 s34 s35) (AND (AND s36 s37 s38) (AND s39 s40))) (AND (AND s41 s42 s43) (THEN s44 s45 s46 s47))) (AND (AND (AND s48 s49 s50) (AND s51 s52) (OR s53 s54 s55)) (AND (AND (AND s56 s57 s58) (THEN s59 s60 s61 s62)) (OR s63 s64 s65))))"
  defaults: {duration: 1}
robots:
  - {id: r01}
world: {port: 27300}
clock: {kind: real, speed: 10}
seed: 1
