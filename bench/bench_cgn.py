"""Contact-GraspNet: our pure-PyTorch model vs the `cgn_pytorch` reference, speed and agreement.

Run (ours only):      .venv/bin/python bench/bench_cgn.py [--device cuda] [--runs 10]
Run (with reference): an interpreter that also has torch_geometric 2.4 + torch_cluster 1.6.3 (+ trimesh,
                      meshcat for cgn_pytorch's imports), with this repo on PYTHONPATH:
    PYTHONPATH=.:services/grasp-proposer <ref-python> bench/bench_cgn.py --reference

Inputs: the three scenes cgn_pytorch ships (its world-frame, mean-centred clouds) and simulated-suite
scenes (our input path). Speed: p50 of one forward pass on 20 000 points, farthest point sampling
included. Agreement: both models get the same sampled centres (captured from the reference's own
forward), then grasp poses, widths and confidences are compared.
"""
from __future__ import annotations

import argparse
import glob
import os
import time
from pathlib import Path

import numpy as np
import torch

from grasp_proposer.contact_graspnet import default_checkpoint, load_model


def shipped_clouds() -> list[tuple[str, np.ndarray]]:
    folder = default_checkpoint().parent.parent / "scenes"
    out = []
    for f in sorted(glob.glob(str(folder / "*.npz"))):
        cloud = np.load(f, allow_pickle=True)["arr_0"][0].astype(np.float32)
        out.append((os.path.basename(f), cloud - cloud.mean(axis=0)))
    return out


def sim_clouds(n_scenes: int = 3) -> list[tuple[str, np.ndarray]]:
    from ovalgrasp.geometry import lift_tabletop
    from sim.suite import load_scene, single_scene, write_scene
    from sim.world import World
    import tempfile
    out = []
    for k, kind in enumerate(["mug", "kettle", "power drill"][:n_scenes]):
        folder = os.path.join(tempfile.mkdtemp(), "scene")
        world = World(single_scene(f"cgn-bench-{k}", kind, 900 + k))
        write_scene(Path(folder), world, world.render(), depth_noise=True, seed=k)
        s = load_scene(folder)
        top = lift_tabletop(s.depth, s.intrinsics, s.T_world_cam)
        keep = (top.points_cam[:, 2] > 0.2) & (top.points_cam[:, 2] < 1.8)
        pts = top.points_world[keep]
        centre = pts[top.height[keep] > 0.01].mean(axis=0)
        local = pts[np.all(np.abs(pts - centre) <= 0.3, axis=1)]
        pick = np.random.default_rng(k).choice(len(local), 20000, replace=len(local) < 20000)
        cloud = local[pick].astype(np.float32)
        out.append((f"sim-{kind}", cloud - cloud.mean(axis=0)))
    return out


def time_ours(model, clouds, device, runs):
    times = []
    with torch.no_grad():
        for _, cloud in clouds:
            pos = torch.as_tensor(cloud, device=device)
            model(pos)  # warm-up
            for _ in range(runs):
                if device == "cuda":
                    torch.cuda.synchronize()
                t = time.perf_counter()
                model(pos)
                if device == "cuda":
                    torch.cuda.synchronize()
                times.append(time.perf_counter() - t)
    return float(np.median(times))


def reference_model(device):
    from cgn_pytorch.contact_graspnet import CGN
    from cgn_pytorch.util import config_utils
    cfg = config_utils.load_config()
    model = CGN(cfg, torch.device(device)).to(device)
    state = torch.load(default_checkpoint(), map_location=device)["state_dict"]
    model.load_state_dict(state, strict=True)
    return model.eval()


def reference_forward(model, pos):
    from torch_geometric.nn import fps
    batch = torch.zeros(pos.shape[0], dtype=torch.int64, device=pos.device)
    idx0 = fps(pos, batch, 2048 / pos.shape[0])
    captured = []
    hooks = [level[0].register_forward_hook(lambda m, i, o: captured.append(o[3])) for level in model.set_abstract_msg]
    try:
        out = model(pos[:, 3:], pcd_poses=pos, batch=batch, idxs=idx0, gripper_depth=0.1034, gripper_width=0.08)
    finally:
        for h in hooks:
            h.remove()
    points, grasps, s, w = out[0][0], out[1][0], out[2][0], out[3][0]
    return {"contacts": points, "poses": grasps, "conf": torch.sigmoid(s), "widths": w,
            "centres": [idx0, captured[1], captured[2]]}


def cluster_neighbourhoods(src, dst, radii, max_neighbours):
    """torch_cluster.radius's neighbour lists, laid out as our model's dense (M,K) index + mask."""
    from torch_cluster import radius
    out = []
    for r in radii:
        row, col = radius(src, dst, r, max_num_neighbors=max_neighbours)
        counts = torch.bincount(row, minlength=dst.shape[0])
        slot = torch.arange(len(row)) - torch.repeat_interleave(torch.cumsum(counts, 0) - counts, counts)
        nb = torch.zeros((dst.shape[0], max_neighbours), dtype=torch.long)
        ok = torch.zeros((dst.shape[0], max_neighbours), dtype=torch.bool)
        nb[row, slot], ok[row, slot] = col, True
        out.append((nb, ok))
    return out


def angle_deg(a, b):
    return np.degrees(np.arccos(np.clip(np.sum(a * b, axis=1), -1, 1)))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--device", default="cpu")
    parser.add_argument("--runs", type=int, default=10)
    parser.add_argument("--reference", action="store_true")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--same-neighbours", action="store_true",
                        help="our model takes its ball neighbourhoods from torch_cluster.radius too: isolates the "
                             "math from the choice of the 64 neighbours kept in a crowded ball")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    model, digest = load_model(default_checkpoint(), args.device)
    clouds = shipped_clouds() + sim_clouds()
    print(f"checkpoint sha256 {digest[:16]}…, device {args.device}, threads {args.threads}, "
          f"{len(clouds)} clouds × {args.runs} runs, 20000 points, 1 pass")
    ours = time_ours(model, clouds, args.device, args.runs)
    print(f"ours:      p50 {ours:.3f} s per forward pass")
    if not args.reference:
        return
    ref = reference_model(args.device)
    if args.same_neighbours:
        import grasp_proposer.cgn_model as ours_model
        ours_model._ball_query_kdtree = cluster_neighbourhoods
    ref_times, rows = [], []
    with torch.no_grad():
        for name, cloud in clouds:
            pos = torch.as_tensor(cloud, device=args.device)
            reference_forward(ref, pos)  # warm-up
            for _ in range(args.runs):
                t = time.perf_counter()
                r = reference_forward(ref, pos)
                ref_times.append(time.perf_counter() - t)
            o = model(pos, centres_idx=r["centres"])
            conf_r, conf_o = r["conf"].cpu().numpy(), torch.sigmoid(o["logits"]).cpu().numpy()
            Pr, Po = r["poses"].cpu().numpy(), o["poses"].cpu().numpy()
            dz, dx = angle_deg(Pr[:, :3, 2], Po[:, :3, 2]), angle_deg(Pr[:, :3, 0], Po[:, :3, 0])
            dw = np.abs(r["widths"].cpu().numpy() - o["widths"].cpu().numpy())
            dc = np.abs(conf_r - conf_o)
            confident = conf_r > 0.5
            both = confident & (conf_o > 0.5)
            match = (dc < 0.05) & (dz < 5) & (dx < 5) & (dw < 0.005)
            rows.append((name, np.median(dc), np.percentile(dc, 95), np.median(dz[both]) if both.any() else np.nan,
                         np.median(dx[both]) if both.any() else np.nan, np.median(dw), match.mean(),
                         (confident == (conf_o > 0.5)).mean()))
    refp = float(np.median(ref_times))
    print(f"reference: p50 {refp:.3f} s per forward pass; ours is {refp / ours:.2f}× faster")
    print("| cloud | |Δconf| p50 | |Δconf| p95 | approach Δ° p50 (both >0.5) | baseline Δ° p50 (both >0.5) | "
          "|Δwidth| p50 (m) | grasps matching | same >0.5 decision |")
    for name, c50, c95, z50, x50, w50, m, agree in rows:
        print(f"| {name} | {c50:.4f} | {c95:.4f} | {z50:.2f} | {x50:.2f} | {w50:.4f} | {100 * m:.1f}% | {100 * agree:.1f}% |")


if __name__ == "__main__":
    main()
