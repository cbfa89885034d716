# The shipped models: name -> robot folder, scene family trained on, checkpoint files in that folder, model card,
# and the model's profile (mnp_drake.models.ModelProfile, read by model_profile):
# - MNP's sampling: `sigma_scale`, `weight_temperature` (default 1) and `rank_candidates` (default true), tuned
#   by `mnp-drake publish` on seen environments;
# - the planner fields a model sets (`replanner`, `shortcut_steps`, `sampled_passes`, `check_batch`,
#   `shortest_of`, `clipped_last`, `screen_candidates`, `screen_edge_points`; the defaults otherwise), chosen
#   by benchmarks and kept by publish; docs/design.md gives the measurement behind each;
# - `uninformed`: the network-free ablation's Gaussian (fitted to the training tuples), its spread and order.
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
    screen_candidates: false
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
    screen_candidates: false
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
    sampled_passes: 3
    screen_candidates: false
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
    screen_candidates: false
  traps2d_wide:
    robot: rigid2d
    family: traps2d_wide
    mnp: mnp_traps2d_wide.pt
    mpnet: mpnet_traps2d_wide.pt
    sigma_scale: 2.0
    rank_candidates: true
    weight_temperature: 1.0
    card: rigid2d/traps2d_wide.md
    uninformed:
      step: 0.31581244126645636
      sigma: 0.32394969730105855
      sigma_scale: 1.5
      rank_candidates: false
    screen_candidates: false
  traps3d:
    robot: point3d
    family: traps3d
    mnp: mnp_traps3d.pt
    mpnet: mpnet_traps3d.pt
    sigma_scale: 1.5
    rank_candidates: true
    weight_temperature: 1.0
    card: point3d/traps3d.md
    uninformed:
      step: 0.26150655037237264
      sigma: 0.3147057910934884
      sigma_scale: 1.5
      rank_candidates: true
    screen_candidates: false
