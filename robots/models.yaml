# The shipped models: name -> robot folder, scene family trained on, and checkpoint files in that folder.
# MnpPlanner.from_pretrained(name, checker) / MPNetPlanner.from_pretrained(name, checker) read this.
# `replanner` (optional): the repair from_pretrained plans with (default rrt); the Panda's models name lbkpiece,
# the repair that solved the most MotionBenchMaker problems (README, the real Panda). publish keeps it.
# `check_batch` (optional, default 4): candidates edge-checked per Drake call; the Panda's models check one at a
# time, since each of its edge checks costs milliseconds on one thread.
# `shortcut_steps` (optional, default 0): OMPL's shortcutting after MNP's and its ablation's PathSimplify (README,
# the paper's table). `sampled_passes` (optional, default 1): bidirectional passes in sampled order, each with fresh
# trees, until one gives a free path, before giving up or repairing (a ranked sampling gets a ranked pass first);
# point2d's, link2's and rigid2d's 3 were chosen on their seen splits, and panda_mbm's 10 let MNP(Origin) spend its
# budget where a pass is blocked (README, the real Panda). publish keeps both.
# `shortest_of` and `clipped_last` (optional, default 1 and false): how a step chooses among its free candidates;
# point2d's model, trained on RRT-Connect's paths, sets 2 and true, which keep its paths within 1.10x BIT*'s.
# `screen_edge_points` (optional, default 8): configurations of each segment at which the screen asks the model's
# configuration-space head; rigid2d's 4 gave shorter paths, fewer edge checks and less time on 1000 unseen queries
# (README, the paper's table). publish keeps these three.
# `sigma_scale`, `weight_temperature` (optional, default 1) and `rank_candidates` (optional, default true): MNP's
# sampling, tuned by publish on seen environments (the fewest edge checks within a point of the best success and
# 10 % of the shortest paths);
# `uninformed`: the network-free ablation's Gaussian (fitted to the training tuples), its spread and order.
models:
  link2:
    robot: link2
    family: simple2d
    mnp: mnp_simple2d.pt
    mpnet: mpnet_simple2d.pt
    sigma_scale: 1.5
    rank_candidates: false
    weight_temperature: .inf
    card: link2/link2.md
    uninformed:
      step: 0.4733950380518614
      sigma: 0.3057740440974194
      sigma_scale: 2.0
      rank_candidates: true
    shortcut_steps: 50
    sampled_passes: 3
  link3:
    robot: link3
    family: simple2d
    mnp: mnp_simple2d.pt
    mpnet: mpnet_simple2d.pt
    sigma_scale: 2.0
    rank_candidates: true
    weight_temperature: .inf
    card: link3/link3.md
    uninformed:
      step: 0.5586673372080856
      sigma: 0.3184172931405034
      sigma_scale: 2.0
      rank_candidates: true
    shortcut_steps: 50
  panda_cubes:
    robot: panda
    family: panda_cubes
    mnp: mnp_panda_cubes.pt
    mpnet: mpnet_panda_cubes.pt
    sigma_scale: 1.0
    card: panda/panda_cubes.md
    uninformed:
      step: 0.7996425001318332
      sigma: 0.2831990916489263
      sigma_scale: 2.0
    replanner: lbkpiece
    check_batch: 1
  panda_mbm:
    robot: panda
    family: panda_mbm
    mnp: mnp_panda_mbm.pt
    mpnet: mpnet_panda_mbm.pt
    sigma_scale: 2.0
    rank_candidates: false
    weight_temperature: 1.0
    card: panda/panda_mbm.md
    uninformed:
      step: 0.2843510333394375
      sigma: 0.1814106733555858
      sigma_scale: 1.5
      rank_candidates: true
    replanner: lbkpiece
    check_batch: 1
    sampled_passes: 10
  panda_shelves:
    robot: panda
    family: panda_shelves
    mnp: mnp_panda_shelves.pt
    mpnet: mpnet_panda_shelves.pt
    sigma_scale: 2.0
    card: panda/panda_shelves.md
    replanner: lbkpiece
    check_batch: 1
    uninformed:
      step: 0.9878432393595317
      sigma: 0.26581178218323753
      sigma_scale: 2.0
    rank_candidates: false
  point2d:
    robot: point2d
    family: simple2d
    mnp: mnp_simple2d.pt
    mpnet: mpnet_simple2d.pt
    sigma_scale: 1.5
    rank_candidates: false
    weight_temperature: 1.0
    card: point2d/point2d.md
    uninformed:
      step: 0.3901749945523021
      sigma: 0.3072230264472392
      sigma_scale: 1.0
      rank_candidates: true
    shortcut_steps: 50
    sampled_passes: 3
    shortest_of: 2
    clipped_last: true
  point3d:
    robot: point3d
    family: complex3d
    mnp: mnp_complex3d.pt
    mpnet: mpnet_complex3d.pt
    sigma_scale: 2.0
    rank_candidates: false
    weight_temperature: .inf
    card: point3d/point3d.md
    uninformed:
      step: 0.5384860659906576
      sigma: 0.2696386953879909
      sigma_scale: 2.0
      rank_candidates: true
    shortcut_steps: 50
  rigid2d:
    robot: rigid2d
    family: simple2d
    mnp: mnp_simple2d.pt
    mpnet: mpnet_simple2d.pt
    sigma_scale: 2.0
    rank_candidates: false
    weight_temperature: .inf
    card: rigid2d/rigid2d.md
    uninformed:
      step: 0.22118094089704032
      sigma: 0.24668171406854028
      sigma_scale: 2.0
      rank_candidates: true
    shortcut_steps: 50
    screen_edge_points: 4
    sampled_passes: 3
  traps2d:
    robot: point2d
    family: traps2d
    mnp: mnp_traps2d.pt
    mpnet: mpnet_traps2d.pt
    sigma_scale: 1.5
    rank_candidates: true
    weight_temperature: .inf
    card: point2d/traps2d.md
    uninformed:
      step: 0.2266675984088746
      sigma: 0.43930580754012855
      sigma_scale: 1.5
      rank_candidates: true
