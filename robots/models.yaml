# The shipped models: name -> robot folder, scene family trained on, and checkpoint files in that folder.
# MnpPlanner.from_pretrained(name, checker) / MPNetPlanner.from_pretrained(name, checker) read this.
models:
  link2:
    robot: link2
    family: simple2d
    mnp: mnp_simple2d.pt
    mpnet: mpnet_simple2d.pt
    sigma_scale: 16.0
    card: link2/link2.md
  link3:
    robot: link3
    family: simple2d
    mnp: mnp_simple2d.pt
    mpnet: mpnet_simple2d.pt
    sigma_scale: 16.0
    card: link3/link3.md
  panda_cubes:
    robot: panda
    family: panda_cubes
    mnp: mnp_panda_cubes.pt
    mpnet: mpnet_panda_cubes.pt
    sigma_scale: 2.0
    card: panda/panda_cubes.md
  panda_shelves:
    robot: panda
    family: panda_shelves
    mnp: mnp_panda_shelves.pt
    mpnet: mpnet_panda_shelves.pt
    sigma_scale: 4.0
    card: panda/panda_shelves.md
  point2d:
    robot: point2d
    family: simple2d
    mnp: mnp_simple2d.pt
    mpnet: mpnet_simple2d.pt
    sigma_scale: 16.0
    card: point2d/point2d.md
  point3d:
    robot: point3d
    family: complex3d
    mnp: mnp_complex3d.pt
    mpnet: mpnet_complex3d.pt
    sigma_scale: 8.0
    card: point3d/point3d.md
  rigid2d:
    robot: rigid2d
    family: simple2d
    mnp: mnp_simple2d.pt
    mpnet: mpnet_simple2d.pt
    sigma_scale: 8.0
    card: rigid2d/rigid2d.md
