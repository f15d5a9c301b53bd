#!/usr/bin/env python3
# Capytaine 3.0 on a mesh TunnelLab made (bench_added_mass_accuracy --export): the same panels in both codes.
# usage: capytaine_on_mesh.py PANELS unbounded|wall HEIGHT K_EXACT
#   PANELS: one panel a line, its four corners x y z (TunnelLab's axes, m; the sphere of
#   examples/sphere.toml); the sway added mass (along y) over rho V, against K_EXACT, is printed
#   as one JSON line. With the wall (z = -HEIGHT) the mesh is turned about x so that the wall is
#   Capytaine's symmetry plane y = 0 (ReflectionSymmetricMesh takes xOz or yOz only, and a
#   rotation keeps the panels' orientation), and the sway becomes its heave.
import sys, json
import numpy as np
import capytaine as cpt

path, case = sys.argv[1], sys.argv[2]
height, k_exact = float(sys.argv[3]), float(sys.argv[4])
rho, radius = 1000.0, 0.5
corners = np.loadtxt(path).reshape(-1, 4, 3)
if case == "wall":   # (x, y, z) -> (x, z + h, -y): a rotation, wall z = -h onto y = 0
    corners = np.stack([corners[..., 0], corners[..., 2] + height, -corners[..., 1]], axis=-1)
vertices = corners.reshape(-1, 3)
faces = np.arange(len(vertices)).reshape(-1, 4)
mesh = cpt.Mesh(vertices=vertices, faces=faces)   # cleaned: shared corners merged, poles triangles
dof = "Sway"
if case == "wall":
    mesh = cpt.ReflectionSymmetricMesh(half=mesh, plane="xOz")
    dof = "Heave"
body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(only=[dof], rotation_center=(0.5, 0, 0)))
pb = cpt.RadiationProblem(body=body, radiating_dof=dof, omega=1.0,
                          free_surface=np.inf, water_depth=np.inf, rho=rho)
res = cpt.BEMSolver(engine=cpt.DefaultMatrixEngine(), method="direct").solve(pb, keep_details=False)
A = float(np.real(res.added_mass[dof]))
V = 4 / 3 * np.pi * radius**3
k = A / (rho * V) / (2 if case == "wall" else 1)   # with the wall: the sphere and its image
print(json.dumps(dict(case=case, faces=int(mesh.nb_faces), k=k, err_pct=100 * (k / k_exact - 1))))
