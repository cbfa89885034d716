import math
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import torch

from mnp_drake.checkpoint import load_checkpoint, save_checkpoint, update_checkpoint
from mnp_drake.networks import (
    MNPModel,
    MPNetModel,
    mixture_log_likelihood,
    mnp_config,
    mpnet_config,
    relaxed_winner_takes_all,
    sample_mixture,
    temper_weights,
)
from mnp_drake.robot import get_robot
from mnp_drake.samplers import likeliest_first, sample_one_mixture
from mnp_drake.serialization import from_dict, load_yaml, to_dict
from mnp_drake.training.dataset import (
    EnvironmentData,
    ExpertDataset,
    load_dataset,
    make_tuples,
    merge_datasets,
    validate_dataset,
)
from mnp_drake.training.generate import GenerateConfig, generate, shard_is_whole, shard_path
from mnp_drake.training.train import TrainConfig, cloud_swap_nll, evaluate, export_program, train


def test_generated_dataset_passes_the_validator(tiny_data):
    folder = tiny_data("point2d")
    report = validate_dataset(folder)
    assert report.ok and report.paths == 9
    ds = load_dataset(folder)
    assert ds.robot == "point2d" and len(ds.environments) == 3
    for env in ds.environments:
        assert env.cloud.shape == (1400, 2)
        for p in env.paths:
            assert len(p) >= 3  # non-trivial: the straight line collides


def _shard_keys(folder, n):
    out = []
    for k in range(n):
        with np.load(shard_path(folder, k)) as z:
            wp, off = z["waypoints"], z["path_offsets"]
            ends = [(wp[off[i]].tolist(), wp[off[i + 1] - 1].tolist()) for i in range(len(off) - 1)]
            out.append((z["env_index"].tolist(), ends, z["cloud"].tobytes()))
    return out


def test_killed_generation_resumes_to_the_same_shards(tmp_path):
    config = dict(
        robot="point2d",
        family="simple2d",
        env_start=0,
        env_stop=4,
        paths_per_env=2,
        planner="rrtconnect",  # returns its first solution: the shards do not depend on the CPU's speed
        time_limit=5.0,
        workers=1,
        seed=5,
        envs_per_shard=1,
        max_ratio=100.0,
    )
    # a job killed (SIGKILL, workers included) once its first shard is written
    cfg_file = tmp_path / "gen.yaml"
    cfg_file.write_text("\n".join(f"{k}: {v}" for k, v in config.items()))
    killed = tmp_path / "killed"
    proc = subprocess.Popen(
        [sys.executable, "-m", "mnp_drake.cli", "generate", "--config", str(cfg_file), "--out", str(killed)],
        start_new_session=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    deadline = time.time() + 120
    while not shard_path(killed, 0).exists() and time.time() < deadline and proc.poll() is None:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    done_before = sorted(p.name for p in killed.glob("shard_*.npz"))
    assert 1 <= len(done_before) < 4
    cfg = from_dict(GenerateConfig, config)
    generate(cfg, killed, progress=False)
    assert sorted(p.name for p in killed.glob("shard_*.npz")) == [f"shard_{k:05d}.npz" for k in range(4)]
    assert not list(killed.glob(".*.tmp"))
    straight = generate(cfg, tmp_path / "straight", progress=False)
    assert _shard_keys(killed, 4) == _shard_keys(straight, 4)
    assert validate_dataset(killed).ok
    # the number of workers is not part of what a job makes: a job may resume with more
    shard_path(killed, 3).unlink()
    generate(from_dict(GenerateConfig, {**config, "workers": 2}), killed, progress=False)
    assert _shard_keys(killed, 4) == _shard_keys(straight, 4)
    # resuming into a folder made with another config is refused
    with pytest.raises(ValueError, match="another config"):
        generate(from_dict(GenerateConfig, {**config, "seed": 6}), killed, progress=False)


def test_tiny_model_trains_and_validation_loss_goes_down(tiny_data, tmp_path):
    ds = load_dataset(tiny_data("point2d"))
    config = TrainConfig(
        kind="mnp",
        preset="tiny",
        epochs=12,
        envs_per_batch=2,
        tuples_per_env=64,
        learning_rate=3e-3,
        validation_fraction=0.34,
        patience=50,
    )
    best = train(config, ds, tmp_path, progress=False)
    ckpt = load_checkpoint(best, robot=get_robot("point2d"), kind="mnp")
    history = ckpt.data["history"]
    assert history[-1]["validation"] < history[0]["validation"]
    assert ckpt.data["dataset"]["digest"] == ds.digest and ckpt.data["seed"] == 0
    assert (tmp_path / "loss.png").stat().st_size > 1000 and (tmp_path / "last.pt").exists()
    # the cloud-swap NLL: with their own clouds it is the held-out NLL of the blocked-state tuples
    swap = cloud_swap_nll(best, ds)
    spec = get_robot("point2d")
    _, held_out = ds.split(config.validation_fraction, config.seed)
    blocked = make_tuples(held_out, spec.lower_array, spec.upper_array, blocked_only=True)
    assert swap.environments == len(blocked) >= 1 and swap.tuples == sum(len(t.current) for t in blocked)
    assert swap.own == pytest.approx(evaluate(ckpt.model, blocked), rel=1e-5) and np.isfinite(swap.swapped)
    with pytest.raises(ValueError, match="another dataset"):
        cloud_swap_nll(best, ExpertDataset(ds.robot, ds.family, ds.environments, "other"))


def test_the_winner_takes_all_weight_brings_the_nearest_mean_to_the_targets(tiny_data, tmp_path):
    ds = load_dataset(tiny_data("point2d"))
    spec = get_robot("point2d")
    tuples = make_tuples(ds, spec.lower_array, spec.upper_array)
    base = dict(
        kind="mnp",
        preset="tiny",
        epochs=6,
        envs_per_batch=2,
        tuples_per_env=64,
        learning_rate=3e-3,
        validation_fraction=0.34,
        patience=50,
    )
    nearest = {}
    for weight in (0.0, 50.0):
        best = train(TrainConfig(**base, wta_weight=weight), ds, tmp_path / str(weight), progress=False)
        ckpt = load_checkpoint(tmp_path / str(weight) / "last.pt")
        assert (ckpt.data["history"][-1]["wta"] is None) == (weight == 0) and best.exists()
        with torch.no_grad():
            loss = [
                relaxed_winner_takes_all(
                    ckpt.model.eval()(
                        torch.from_numpy(t.cloud[None]),
                        torch.zeros(len(t.current), dtype=torch.long),
                        torch.from_numpy(t.current),
                        torch.from_numpy(t.goal),
                    )[1],
                    torch.from_numpy(t.target),
                    0.0,
                )
                for t in tuples
            ]
        nearest[weight] = float(torch.stack(loss).mean())
    assert nearest[50.0] < 0.9 * nearest[0.0]  # without the term wired in, the two runs are the same


def test_training_resumes_from_last_checkpoint(tiny_data, tmp_path):
    ds = load_dataset(tiny_data("point2d"))
    short = TrainConfig(
        preset="tiny", epochs=3, envs_per_batch=2, tuples_per_env=16, validation_fraction=0.34
    )
    train(short, ds, tmp_path, progress=False)
    first = load_checkpoint(tmp_path / "last.pt").data
    assert first["epoch"] == 2
    with pytest.raises(ValueError, match="another dataset or config"):
        train(
            TrainConfig(
                preset="tiny", epochs=5, envs_per_batch=2, tuples_per_env=16, validation_fraction=0.34, seed=1
            ),
            ds,
            tmp_path,
            progress=False,
        )
    train(short, ds, tmp_path, progress=False)  # nothing left to do: the history is kept, not redone
    assert load_checkpoint(tmp_path / "last.pt").data["history"] == first["history"]
    # a run made before a config field existed resumes, read as that field's default
    update_checkpoint(
        tmp_path / "last.pt",
        train_config={k: v for k, v in first["train_config"].items() if k != "keep_epochs"},
    )
    train(short, ds, tmp_path, progress=False)
    with pytest.raises(
        ValueError, match="another dataset or config"
    ):  # but not where it differs from that default
        train(
            TrainConfig(
                preset="tiny",
                epochs=3,
                envs_per_batch=2,
                tuples_per_env=16,
                validation_fraction=0.34,
                keep_epochs=True,
            ),
            ds,
            tmp_path,
            progress=False,
        )


def test_a_fine_tuning_stage_starts_from_its_checkpoint_and_refuses_another_split_or_size(
    tiny_data, tiny_checkpoint, tmp_path
):
    ds = load_dataset(tiny_data("point2d"))
    start = tiny_checkpoint("point2d")
    start_weights = load_checkpoint(start).model.state_dict()
    # the fixture's split and sizes; a step size of 1e-12 leaves the weights where the stage began
    stage = dict(
        preset="tiny",
        epochs=1,
        envs_per_batch=2,
        tuples_per_env=16,
        learning_rate=1e-12,
        validation_fraction=0.34,
    )
    tuned = load_checkpoint(
        train(TrainConfig(**stage, init_from=str(start)), ds, tmp_path / "tuned", progress=False)
    )
    fresh = load_checkpoint(
        train(TrainConfig(**stage), ds, tmp_path / "fresh", progress=False)
    ).model.state_dict()
    for name, weight in tuned.model.state_dict().items():
        assert torch.allclose(weight, start_weights[name], atol=1e-6), name
    assert any(not torch.allclose(fresh[name], start_weights[name]) for name in fresh)
    assert (
        tuned.data["init_from"]["source"] == str(start)
        and tuned.data["init_from"]["dataset_digest"] == ds.digest
    )
    with pytest.raises(ValueError, match="init_from: .*another split"):
        train(
            TrainConfig(**{**stage, "validation_fraction": 0.5}, init_from=str(start)),
            ds,
            tmp_path / "split",
            progress=False,
        )
    with pytest.raises(ValueError, match="init_from: .*other network sizes"):
        train(
            TrainConfig(**{**stage, "preset": "small"}, init_from=str(start)),
            ds,
            tmp_path / "size",
            progress=False,
        )
    with pytest.raises(ValueError, match="init_from: .*link2"):
        train(TrainConfig(**stage, init_from="link2"), ds, tmp_path / "robot", progress=False)


def test_a_stage_repeated_with_another_seed_keeps_its_bases_split_by_split_seed(
    tiny_data, tiny_checkpoint, tmp_path
):
    from mnp_drake.training.select import validation_envs

    ds = load_dataset(tiny_data("point2d"))
    start = str(tiny_checkpoint("point2d"))
    stage = dict(
        preset="tiny",
        epochs=1,
        envs_per_batch=2,
        tuples_per_env=16,
        learning_rate=1e-3,
        validation_fraction=0.34,
        keep_epochs=True,
        init_from=start,
    )
    assert (
        ds.split(0.34, 0)[1].environments[0].env != ds.split(0.34, 1)[1].environments[0].env
    )  # seed 1 alone splits otherwise
    with pytest.raises(ValueError, match="init_from: .*another split.*split_seed: 0"):
        train(TrainConfig(**stage, seed=1), ds, tmp_path / "refused", progress=False)
    base = load_checkpoint(
        train(TrainConfig(**stage), ds, tmp_path / "seed0", progress=False)
    ).model.state_dict()
    again = load_checkpoint(
        train(TrainConfig(**stage, seed=1, split_seed=0), ds, tmp_path / "seed1", progress=False)
    )
    assert (
        validation_envs(tmp_path / "seed1", ds)
        == validation_envs(tmp_path / "seed0", ds)
        == [ds.split(0.34, 0)[1].environments[0].env]
    )
    assert again.data["train_config"]["seed"] == 1 and again.data["train_config"]["split_seed"] == 0
    assert any(
        not torch.allclose(weight, base[name]) for name, weight in again.model.state_dict().items()
    )  # its own batches


def test_kept_epochs_are_scored_held_out_and_the_best_two_sided_within_the_ratio_is_chosen(
    tiny_data, tiny_checkpoint, tmp_path, caplog
):
    import logging
    import shutil

    from mnp_drake.checkpoint import update_checkpoint
    from mnp_drake.training.select import EpochScore, choose_epoch, score_epochs, validation_envs

    ds = load_dataset(tiny_data("point2d"))
    run = tmp_path / "run"
    train(
        TrainConfig(
            preset="tiny",
            epochs=3,
            envs_per_batch=2,
            tuples_per_env=16,
            validation_fraction=0.34,
            keep_epochs=True,
        ),
        ds,
        run,
        progress=False,
    )
    kept = sorted(run.glob("epoch_*.pt"))
    assert [load_checkpoint(p).data["epoch"] for p in kept] == [0, 1, 2]
    last = load_checkpoint(run / "last.pt").model.state_dict()
    for name, weight in load_checkpoint(kept[-1]).model.state_dict().items():
        assert torch.equal(weight, last[name]), name
    held_out = validation_envs(run, ds)
    trained_on = {e.env for e in ds.split(0.34, 0)[0].environments}
    assert held_out and not set(held_out) & trained_on
    shutil.copy(
        kept[0], run / "epoch_003.pt"
    )  # epoch 0's weights again: the same states must give the same scores
    with caplog.at_level(logging.WARNING, logger="mnp_drake.training.select"):
        scores = score_epochs(
            run, ds, tiny_checkpoint("point2d", "mpnet"), states_per_env=8, blocked_states=6, progress=False
        )
    assert "another dataset" not in caplog.text  # the MPNet was trained on this run's data
    assert [s.epoch for s in scores] == [0, 1, 2, 0]
    assert (scores[3].ratio, scores[3].two_sided, scores[3].heavy) == (
        scores[0].ratio,
        scores[0].two_sided,
        scores[0].heavy,
    )
    assert all(0.0 <= s.two_sided <= 1.0 and 1.0 <= s.heavy <= 4.0 for s in scores)
    with pytest.raises(ValueError, match="dataset: .*another dataset"):
        validation_envs(run, ExpertDataset(ds.robot, ds.family, ds.environments, "0" * 64))
    other_mpnet = tmp_path / "mpnet.pt"
    shutil.copy(tiny_checkpoint("point2d", "mpnet"), other_mpnet)
    update_checkpoint(
        other_mpnet, dataset={**load_checkpoint(other_mpnet).data["dataset"], "digest": "0" * 64}
    )
    with caplog.at_level(logging.WARNING, logger="mnp_drake.training.select"):
        score_epochs(run, ds, other_mpnet, states_per_env=2, blocked_states=2, progress=False)
    assert "mpnet_model: trained on another dataset" in caplog.text

    made = [
        EpochScore(e, run / f"epoch_{e:03d}.pt", None, ratio, two, 2.0)
        for e, ratio, two in [(0, 0.5, 0.3), (1, 0.7, 0.9), (2, 0.55, 0.45), (3, 0.6, 0.45)]
    ]
    assert (
        choose_epoch(made).epoch == 2
    )  # epoch 1 has more two-sided states but too many collisions; 2 ties 3, and is earlier
    assert choose_epoch(made, max_ratio=0.4).epoch == 0  # none within: the fewest collisions
    from mnp_drake.training.publish import publish

    for wrong in ("epoch_009.pt", "../run/best.pt"):
        with pytest.raises(ValueError, match="checkpoint: expected a checkpoint file in"):
            publish(run, "mine", tmp_path, checkpoint=wrong)
    with pytest.raises(
        ValueError, match="robots_dir: a shipped robot's card"
    ):  # its card would measure the installed model
        publish(run, "mine", tmp_path)


def test_an_expert_padding_keeps_the_paths_that_far_from_the_obstacles(tmp_path):
    from dataclasses import replace

    from mnp_drake.collision import make_world
    from mnp_drake.paths import is_feasible
    from mnp_drake.scenes import make_scene

    common = dict(
        robot="point2d",
        family="simple2d",
        env_start=0,
        env_stop=2,
        paths_per_env=3,
        time_limit=0.1,
        workers=1,
        seed=4,
    )
    plain = load_dataset(generate(GenerateConfig(**common), tmp_path / "plain", progress=False))
    padded = load_dataset(
        generate(GenerateConfig(**common, expert_padding=1.0), tmp_path / "padded", progress=False)
    )
    wide = replace(get_robot("point2d"), env_collision_padding=1.0)
    near_misses = 0
    for a, b in zip(plain.environments, padded.environments):
        np.testing.assert_array_equal(a.cloud, b.cloud)  # the same clouds
        world = make_world(wide, make_scene("simple2d", b.env))
        assert all(is_feasible(world, p) for p in b.paths)
        near_misses += sum(not is_feasible(world, p) for p in a.paths)
    assert near_misses > 0  # the robot's own padding lets paths come closer
    with pytest.raises(ValueError, match="expert_padding"):
        GenerateConfig(**common, expert_padding=-0.1)


def test_batched_query_draws_plan_the_samplers_queries_in_turn(tmp_path):
    from mnp_drake.collision import make_world
    from mnp_drake.queries import family_queries
    from mnp_drake.scenes import make_scene
    from mnp_drake.training.generate import environment_cloud

    config = GenerateConfig(
        robot="point2d",
        family="simple2d",
        env_start=0,
        env_stop=1,
        paths_per_env=3,
        time_limit=0.1,
        max_ratio=100.0,
        workers=1,
        seed=5,
        query_batch=8,
    )
    env = load_dataset(generate(config, tmp_path / "batched", progress=False)).environments[0]
    _, rng = environment_cloud(config, 0, make_world("point2d", make_scene("simple2d", 0)))
    drawn = family_queries(make_world("point2d", make_scene("simple2d", 0)), 8, rng)
    # each path solves one of the first queries of the single batch, in order (a dropped one is skipped)
    ends = [(q.start, q.goal) for q in drawn]
    used = [
        next(i for i, (s, g) in enumerate(ends) if np.allclose(p[0], s) and np.allclose(p[-1], g))
        for p in env.paths
    ]
    assert len(env.paths) == 3 and used == sorted(set(used))
    with pytest.raises(ValueError, match="query_batch"):
        GenerateConfig(robot="point2d", family="simple2d", query_batch=0)


def test_a_feasible_expert_with_simplification_gives_shorter_valid_paths(tmp_path):
    from mnp_drake.collision import make_world
    from mnp_drake.paths import is_feasible, path_length
    from mnp_drake.scenes import make_scene

    common = dict(
        robot="point2d",
        family="simple2d",
        env_start=0,
        env_stop=2,
        paths_per_env=3,
        planner="rrtconnect",
        time_limit=0.5,
        convergence=None,
        max_ratio=100.0,
        workers=1,
        seed=3,
    )
    raw = load_dataset(
        generate(GenerateConfig(**common, simplify_time=0.0), tmp_path / "raw", progress=False)
    )
    simplified = load_dataset(
        generate(GenerateConfig(**common, simplify_time=0.2), tmp_path / "simplified", progress=False)
    )
    raw_length = simplified_length = 0.0
    for a, b in zip(raw.environments, simplified.environments):
        world = make_world("point2d", make_scene("simple2d", b.env))
        for p, q in zip(a.paths, b.paths):
            np.testing.assert_allclose(p[[0, -1]], q[[0, -1]])  # the same queries
            assert is_feasible(world, q)
            raw_length += path_length(p)
            simplified_length += path_length(q)
    assert simplified_length < 0.95 * raw_length
    with pytest.raises(ValueError, match="planner"):
        GenerateConfig(**{**common, "planner": "rrt_connect"})
    with pytest.raises(ValueError, match="simplify_time"):
        GenerateConfig(**common, simplify_time=-1.0)


def test_a_dataset_made_before_a_config_field_existed_resumes(tmp_path):
    import yaml

    config = GenerateConfig(
        robot="point2d",
        family="simple2d",
        env_start=0,
        env_stop=2,
        paths_per_env=1,
        time_limit=0.05,
        workers=1,
        envs_per_shard=1,
        seed=2,
    )
    out = generate(config, tmp_path / "old", progress=False)
    header = out / "dataset.yaml"
    raw = yaml.safe_load(header.read_text())
    del raw["config"]["expert_padding"]  # as written before the field was added
    header.write_text(yaml.safe_dump(raw))
    shard_path(out, 1).unlink()
    generate(config, out, progress=False)
    assert len(load_dataset(out).environments) == 2
    with pytest.raises(ValueError, match="another config"):
        generate(GenerateConfig(**{**to_dict(config), "expert_padding": 0.5}), out, progress=False)


def test_two_jobs_in_one_family_merge_by_environment():
    rng = np.random.default_rng(0)

    def cloud():
        return rng.normal(size=(5, 2)).astype(np.float32)

    def path():
        return rng.normal(size=(3, 2))

    a = ExpertDataset(
        "point2d",
        "simple2d",
        [EnvironmentData(0, cloud(), [path()]), EnvironmentData(1, cloud(), [path()])],
        "a",
    )
    b = ExpertDataset(
        "point2d",
        "simple2d",
        [EnvironmentData(1, cloud(), [path(), path()]), EnvironmentData(2, cloud(), [path()])],
        "b",
    )
    merged = merge_datasets([a, b])
    assert [e.env for e in merged.environments] == [0, 1, 2] and merged.num_paths == a.num_paths + b.num_paths
    one = merged.environments[1]
    assert one.cloud is a.environments[1].cloud  # the first job's cloud
    assert all(
        np.array_equal(p, q) for p, q in zip(one.paths, a.environments[1].paths + b.environments[0].paths)
    )
    assert merged.digest not in ("a", "b") and merged.digest != merge_datasets([b, a]).digest
    with pytest.raises(ValueError, match="one robot and family"):
        merge_datasets([a, ExpertDataset("rigid2d", "simple2d", [], "c")])
    with pytest.raises(ValueError, match="at least one"):
        merge_datasets([])


def test_tuples_cover_both_directions(tiny_data):
    ds = load_dataset(tiny_data("point2d"))
    spec = get_robot("point2d")
    envs = make_tuples(ds, spec.lower_array, spec.upper_array)
    steps = sum(len(p) - 1 for e in ds.environments for p in e.paths)
    assert sum(len(t.current) for t in envs) == 2 * steps
    assert all(np.abs(t.current).max() <= 1 for t in envs)


@pytest.mark.parametrize("max_step", [None, 2.0])
def test_blocked_only_drops_each_paths_last_straight_segment(max_step):
    corner = np.array([[-10.0, -10.0], [0.0, -10.0], [0.0, 0.0], [10.0, 0.0]])
    ds = ExpertDataset("point2d", "simple2d", [EnvironmentData(0, np.zeros((4, 2)), [corner])], "test")
    spec = get_robot("point2d")
    every = make_tuples(ds, spec.lower_array, spec.upper_array, max_step=max_step)[0]
    blocked = make_tuples(ds, spec.lower_array, spec.upper_array, max_step=max_step, blocked_only=True)[0]

    def metres(q):
        return spec.lower_array + (q + 1) / 2 * (spec.upper_array - spec.lower_array)

    # forward, the last segment starts at (0, 0); backward (goal (-10, -10)) it starts at (0, -10)
    def on_last(c, g):
        return np.where(
            g[:, 0] > 0, (c[:, 1] > -1e-4) & (c[:, 0] > -1e-4), (c[:, 1] < -10 + 1e-4) & (c[:, 0] < 1e-4)
        )

    cur, goal = metres(every.current), metres(every.goal)
    keep = ~on_last(cur, goal)
    assert 0 < keep.sum() < len(cur)
    np.testing.assert_allclose(metres(blocked.current), cur[keep], atol=1e-4)
    np.testing.assert_allclose(blocked.target, every.target[keep])
    assert not np.any(
        np.all(np.isclose(blocked.target, blocked.goal), axis=1)
    )  # no target is the goal itself


def _two_mode_data(n=2048, seed=0):
    """c_t = (-0.5, 0), goal = (0.5, 0); the expert goes round the obstacle at the origin above or below."""
    rng = np.random.default_rng(seed)
    cur = np.tile([-0.5, 0.0], (n, 1)).astype(np.float32)
    goal = np.tile([0.5, 0.0], (n, 1)).astype(np.float32)
    up = rng.random(n) < 0.5
    nxt = np.where(up[:, None], [0.0, 0.4], [0.0, -0.4]).astype(np.float32) + rng.normal(
        0, 0.02, (n, 2)
    ).astype(np.float32)
    cloud = torch.from_numpy(rng.uniform(-0.1, 0.1, (1, 64, 2)).astype(np.float32))
    return cloud, torch.from_numpy(cur), torch.from_numpy(goal), torch.from_numpy(nxt)


def _fit(model, steps=600, lr=3e-3):
    torch.manual_seed(0)
    cloud, cur, goal, nxt = _two_mode_data()
    idx = torch.zeros(len(cur), dtype=torch.long)
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    for _ in range(steps):
        loss = model.loss(cloud, idx, cur, goal, nxt)
        opt.zero_grad()
        loss.backward()
        opt.step()
    model.eval()
    return model(cloud, idx[:1], cur[:1], goal[:1])


def test_mdn_keeps_both_modes_mse_averages_them():
    torch.manual_seed(0)
    mdn = MNPModel(mnp_config("tiny", dim=2, workspace_dim=2, cloud_scale=1.0, num_components=4))
    log_w, means, sigmas = _fit(mdn)
    w, mu = log_w.exp()[0].detach().numpy(), means[0].detach().numpy()
    for mode in ([0.0, 0.4], [0.0, -0.4]):
        near = np.linalg.norm(mu - mode, axis=1) < 0.1
        assert w[near].sum() > 0.35, (mode, w, mu)
    samples = sample_mixture(log_w, means, sigmas, 2000, torch.Generator().manual_seed(0))[0].detach().numpy()
    assert np.mean(np.abs(samples[:, 1]) < 0.15) < 0.1  # few samples in the obstacle between the modes
    torch.manual_seed(0)
    mse = MPNetModel(
        mpnet_config("tiny", dim=2, workspace_dim=2, num_points=64, cloud_scale=1.0, dropout=0.0)
    )
    pred = _fit(mse)[0].detach().numpy()
    np.testing.assert_allclose(pred, [0.0, 0.0], atol=0.08)  # the average: inside the obstacle


def test_relaxed_winner_takes_all_spreads_nested_means_over_the_target_modes():
    gen = torch.Generator().manual_seed(0)
    targets = torch.cat(
        [torch.tensor([[0.0, 0.4]]).repeat(256, 1), torch.tensor([[0.0, -0.4]]).repeat(256, 1)]
    )
    targets = targets + 0.02 * torch.randn(targets.shape, generator=gen)
    fitted = {}
    for epsilon in (
        0.05,
        0.5,
    ):  # 0.5 with two means: each pulled equally by every target, their plain average
        means = (
            torch.tensor([[[0.0, 0.01], [0.0, -0.01]]]) + 0.001 * torch.randn(1, 2, 2, generator=gen)
        ).requires_grad_()
        opt = torch.optim.SGD([means], lr=0.2)
        for _ in range(300):
            opt.zero_grad()
            relaxed_winner_takes_all(means.expand(len(targets), -1, -1), targets, epsilon).backward()
            opt.step()
        fitted[epsilon] = means[0].detach().numpy()
    np.testing.assert_allclose(np.sort(fitted[0.05][:, 1]), [-0.4, 0.4], atol=0.05)  # one mean on each mode
    np.testing.assert_allclose(fitted[0.5], 0.0, atol=0.02)  # both in the gap between them


class _AboveLine(torch.nn.Module):
    """A configuration-space head that predicts collision where y > 0.3."""

    def forward(self, z: torch.Tensor, configs: torch.Tensor) -> torch.Tensor:
        return 20.0 * (configs[..., 1] - 0.3)


def _planar_model_colliding_above_the_line(num_components: int) -> tuple[MNPModel, torch.Tensor]:
    """A tiny 2-D MNP (float64) whose head is :class:`_AboveLine`, and a latent z (1, Z) for it."""
    model = MNPModel(
        mnp_config(
            "tiny",
            dim=2,
            workspace_dim=2,
            cloud_scale=1.0,
            num_components=num_components,
            cspace_hidden=(16,),
        )
    ).double()
    model.cspace = _AboveLine()
    return model, torch.zeros(1, model.config.latent_dim, dtype=torch.float64)


def test_the_mode_objective_that_keeps_sides_gives_no_gradient_across_the_line():
    model, z = _planar_model_colliding_above_the_line(4)
    current, goal = (
        torch.tensor([[0.0, 0.0]], dtype=torch.float64),
        torch.tensor([[0.5, 0.0]], dtype=torch.float64),
    )
    means = torch.tensor(
        [[[0.3, 0.2], [0.2, 0.4], [0.3, -0.2], [0.1, -0.3]]], dtype=torch.float64
    )  # two left of c_t -> goal (the second colliding), two right
    left = means[0, :, 1] > 0
    grads = {}
    for keep in (False, True):
        log_w = torch.log(torch.tensor([[0.4, 0.1, 0.3, 0.2]], dtype=torch.float64)).requires_grad_()
        value = model.colliding_mode_weight(
            z, current, log_w, means, 8, cross_entropy=True, goal=goal if keep else None
        ).sum()
        value.backward()
        grads[keep] = (float(value.detach()), log_w.grad[0])
    assert grads[True][0] == pytest.approx(grads[False][0])  # the same objective
    # raising every log weight on one side (each side's own split unchanged) moves weight across the line:
    # the plain objective is pushed by it, the kept one not at all, and still moves weight within the left
    # side
    assert abs(float(grads[False][1][left].sum())) > 1e-2
    assert abs(float(grads[True][1][left].sum())) < 1e-12 and float(grads[True][1][1]) > 1e-2
    with pytest.raises(ValueError, match="planar"):
        model3 = MNPModel(
            mnp_config("tiny", dim=3, workspace_dim=3, cloud_scale=1.0, num_components=2, cspace_hidden=(8,))
        )
        model3.colliding_mode_weight(
            torch.randn(1, model3.config.latent_dim),
            torch.zeros(1, 3),
            torch.zeros(1, 2),
            torch.zeros(1, 2, 3),
            4,
            goal=torch.ones(1, 3),
        )


def test_the_mode_objective_at_the_sigma_points_scores_a_spread_that_reaches_into_an_obstacle():
    model, z = _planar_model_colliding_above_the_line(2)
    current = torch.tensor([[0.0, 0.0]], dtype=torch.float64)
    means = torch.tensor([[[0.3, 0.1], [0.3, -0.2]]], dtype=torch.float64)  # both means and their edges free
    log_w = torch.log(torch.tensor([[0.5, 0.5]], dtype=torch.float64))
    sigmas = torch.tensor(
        [[0.3, 0.05]], dtype=torch.float64, requires_grad=True
    )  # the first mode's spread reaches y = 0.4
    means_alone = float(model.colliding_mode_weight(z, current, log_w, means, 8))
    value = model.colliding_mode_weight(z, current, log_w, means, 8, sigmas=sigmas).sum()
    value.backward()
    assert means_alone < 0.02  # scored by its means, the mixture looks free
    # the first mode's point at mu + sigma e_y (y = 0.4) collides: one of its five points, half the weight
    assert float(value.detach()) == pytest.approx(0.5 / 5, abs=0.02)
    assert (
        float(sigmas.grad[0, 0]) > 0.1 and abs(float(sigmas.grad[0, 1])) < 1e-3
    )  # narrowing the wide spread lowers it
    narrow = model.colliding_mode_weight(
        z, current, log_w, means, 8, sigmas=torch.full((1, 2), 1e-9, dtype=torch.float64)
    )
    assert float(narrow) == pytest.approx(means_alone, abs=1e-6)  # no spread: the means' objective


def test_weight_temperature_gives_minor_modes_their_share():
    log_w = torch.log(torch.tensor([[0.96, 0.04]]))
    means = torch.tensor([[[-1.0, 0.0], [1.0, 0.0]]])
    sigmas = torch.tensor([[0.05, 0.05]])
    assert torch.equal(temper_weights(log_w, 1.0), log_w)
    np.testing.assert_allclose(
        temper_weights(log_w, 2.0).exp()[0].numpy(),
        [0.96**0.5, 0.04**0.5] / np.sum([0.96**0.5, 0.04**0.5]),
        rtol=1e-5,
    )
    np.testing.assert_allclose(temper_weights(log_w, math.inf).exp()[0].numpy(), [0.5, 0.5], rtol=1e-6)
    share = {}
    for t in (1.0, math.inf):
        samples = sample_mixture(
            temper_weights(log_w, t), means, sigmas, 4000, torch.Generator().manual_seed(0)
        )[0].numpy()
        share[t] = np.mean(samples[:, 0] > 0)  # drawn from the minor mode
    assert share[1.0] == pytest.approx(0.04, abs=0.015) and share[math.inf] == pytest.approx(0.5, abs=0.03)


def test_mixture_log_likelihood_matches_a_direct_computation():
    log_w = torch.log(torch.tensor([[0.3, 0.7]]))
    means = torch.tensor([[[0.0, 0.0], [1.0, 1.0]]])
    sigmas = torch.tensor([[0.5, 2.0]])
    x = torch.tensor([[0.2, -0.1]])
    direct = sum(
        w * np.exp(-np.sum((x.numpy()[0] - m.numpy()) ** 2) / (2 * s**2)) / (2 * np.pi * s**2)
        for w, m, s in zip([0.3, 0.7], means[0], [0.5, 2.0])
    )
    assert float(mixture_log_likelihood(log_w, means, sigmas, x)) == pytest.approx(np.log(direct), rel=1e-5)


def test_the_planners_one_mixture_sampling_and_ranking_are_torchs_own():
    """The sampler's numpy path draws the same samples as sample_mixture from the same generator, and ranks
    them in mixture_log_likelihood's order."""
    gen = torch.Generator().manual_seed(3)
    for _ in range(50):
        k, d, n = 5, 3, 40
        log_w = torch.log_softmax(torch.randn(1, k, generator=gen), dim=1)
        means = torch.rand(1, k, d, generator=gen) * 2 - 1
        sigmas = torch.rand(1, k, generator=gen) * 0.3 + 0.01
        seed = int(torch.randint(2**31, (1,), generator=gen))
        expected = sample_mixture(log_w, means, sigmas * 1.5, n, torch.Generator().manual_seed(seed))[0]
        got = sample_one_mixture(
            log_w[0], means[0].numpy(), sigmas[0].numpy() * 1.5, n, torch.Generator().manual_seed(seed)
        )
        np.testing.assert_array_equal(got, expected.numpy())
        ll = mixture_log_likelihood(
            log_w.expand(n, -1), means.expand(n, -1, -1), sigmas.expand(n, -1), expected
        )
        order = likeliest_first(log_w[0].numpy(), means[0].numpy(), sigmas[0].numpy(), got)
        assert np.all(np.diff(ll.numpy()[order]) <= 1e-6 * np.abs(ll.numpy()[order][1:]))


def test_pnet_applies_its_layers_as_the_modules_do_after_a_training_step_and_a_state_load():
    torch.manual_seed(0)
    model = MNPModel(mnp_config("tiny", dim=3, workspace_dim=3, cloud_scale=20.0))
    pnet = model.pnet
    z, current, goal = torch.randn(5, 8), torch.rand(5, 3), torch.rand(5, 3)

    def modules(z, current, goal):  # the nn.Module path the layers stand for
        h = pnet.body(torch.cat([z, current, goal], dim=1))
        return torch.log_softmax(pnet.logits(h), dim=1), pnet.means(h), pnet.sigmas(h)

    optimizer = torch.optim.SGD(pnet.parameters(), lr=0.1)
    pnet.features(z, current, goal).sum().backward()
    assert all(p.grad is not None for p in pnet.body.parameters())
    optimizer.step()
    other = MNPModel(mnp_config("tiny", dim=3, workspace_dim=3, cloud_scale=20.0))
    other.load_state_dict(model.state_dict())
    for net in (pnet, other.pnet):
        with torch.no_grad():
            torch.testing.assert_close(
                net.features(z, current, goal), net.body(torch.cat([z, current, goal], 1))
            )
    log_w, means, _ = pnet(z, current, goal)
    reference = modules(z, current, goal)
    torch.testing.assert_close(log_w, reference[0])
    torch.testing.assert_close(means.reshape(5, -1), reference[1])


def test_enet_takes_any_number_of_points():
    model = MNPModel(mnp_config("tiny", dim=3, workspace_dim=3, cloud_scale=20.0))
    for n in (1, 50, 1000):
        assert model.enet(torch.zeros(2, n, 3)).shape == (2, 8)


def test_checkpoints_round_trip_and_reject_misuse(tiny_checkpoint, tmp_path):
    best = tiny_checkpoint("point2d")
    ckpt = load_checkpoint(best, robot=get_robot("point2d"))
    copy = tmp_path / "copy.pt"
    save_checkpoint(copy, ckpt.model, get_robot("point2d"), seed=7)
    again = load_checkpoint(copy)
    for a, b in zip(ckpt.model.state_dict().values(), again.model.state_dict().values()):
        assert torch.equal(a, b)
    with pytest.raises(ValueError, match="trained for robot 'point2d', not 'link2'"):
        load_checkpoint(best, robot=get_robot("link2"))
    with pytest.raises(ValueError, match="holds an mnp model"):
        load_checkpoint(best, kind="mpnet")
    broken = tmp_path / "broken.pt"
    broken.write_bytes(best.read_bytes()[:1000])
    with pytest.raises(ValueError, match="not a readable"):
        load_checkpoint(broken)
    with pytest.raises(ValueError, match="does not exist"):
        load_checkpoint(tmp_path / "nothing.pt")


@pytest.mark.parametrize("kind", ["mnp", "mpnet"])
def test_exported_program_matches_eager(tiny_checkpoint, tmp_path, kind):
    best = tiny_checkpoint("point2d", kind)
    model = load_checkpoint(best).model.eval()
    ts = torch.export.load(str(export_program(best, tmp_path / "model.pt2"))).module()
    rng = np.random.default_rng(0)
    n = getattr(model.config, "num_points", 300)
    args = (
        torch.from_numpy(rng.normal(size=(2, n, 2)).astype(np.float32)) * 10,
        torch.tensor([0, 1, 1, 0]),
        torch.from_numpy(rng.uniform(-1, 1, (4, 2)).astype(np.float32)),
        torch.from_numpy(rng.uniform(-1, 1, (4, 2)).astype(np.float32)),
    )
    with torch.no_grad():
        eager, traced = model(*args), ts(*args)
    for a, b in zip(
        eager if isinstance(eager, tuple) else (eager,), traced if isinstance(traced, tuple) else (traced,)
    ):
        torch.testing.assert_close(a, b)


def test_yaml_configs_reject_unknown_keys(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("kind: mnp\nlearning_rat: 0.1\n")
    with pytest.raises(ValueError, match="unknown keys \\['learning_rat'\\]"):
        load_yaml(TrainConfig, bad)
    bad.write_text("robot: point2d\nfamily: simple2d\nenv_stop: ten\n")
    with pytest.raises(ValueError, match="env_stop: expected an integer"):
        load_yaml(GenerateConfig, bad)
    with pytest.raises(ValueError, match="meant for"):
        GenerateConfig(robot="panda", family="simple2d")


def test_two_processes_train_data_parallel_along_the_one_process_loss_curve(tiny_data, tmp_path):
    import yaml

    data = tiny_data("point2d")
    config = dict(
        kind="mnp",
        preset="tiny",
        epochs=3,
        envs_per_batch=2,
        tuples_per_env=32,
        learning_rate=3e-3,
        validation_fraction=0.34,
        seed=4,
    )
    (tmp_path / "train.yaml").write_text(yaml.safe_dump(config))
    train(TrainConfig(**config), load_dataset(data), tmp_path / "one", progress=False)
    command = [sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc-per-node", "2"]
    command += ["-m", "mnp_drake.cli", "train", "--data", str(data), "--config", str(tmp_path / "train.yaml")]
    done = subprocess.run(
        [*command, "--out", str(tmp_path / "two")],
        capture_output=True,
        text=True,
        timeout=600,
        env={**os.environ, "OMP_NUM_THREADS": "1"},
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.count("best checkpoint") == 1  # rank 0 alone writes and reports
    one, two = (load_checkpoint(tmp_path / run / "last.pt").data["history"] for run in ("one", "two"))
    assert len(one) == len(two) == 3 and one[0]["processes"] == 1 and two[0]["processes"] == 2
    for key in ("train", "validation"):
        np.testing.assert_allclose([h[key] for h in two], [h[key] for h in one], rtol=1e-4, atol=1e-5)


def test_shipped_configs_parse():
    from importlib.resources import files

    configs = list((files("mnp_drake.training") / "configs").iterdir())
    assert configs
    for c in configs:
        cls = GenerateConfig if c.name.endswith("_data.yaml") else TrainConfig
        load_yaml(cls, c)


def test_ray_generation_on_a_local_instance(tmp_path):
    ray = pytest.importorskip("ray", reason="Ray is not installed (pip install 'mnp-drake[ray]')")
    ray.init(num_cpus=1, include_dashboard=False)
    try:
        cfg = GenerateConfig(
            robot="point2d",
            family="simple2d",
            env_stop=2,
            paths_per_env=1,
            time_limit=0.05,
            envs_per_shard=1,
            max_ratio=100.0,
        )
        generate(cfg, tmp_path, ray_address="auto", progress=False)
        assert validate_dataset(tmp_path).ok and len(list(tmp_path.glob("shard_*.npz"))) == 2
    finally:
        ray.shutdown()


def test_a_truncated_shard_is_detected_and_made_again(tmp_path):
    config = GenerateConfig(
        robot="point2d",
        family="simple2d",
        env_start=0,
        env_stop=2,
        paths_per_env=2,
        planner="rrtconnect",
        time_limit=5.0,
        workers=1,
        seed=5,
        envs_per_shard=1,
    )
    out = generate(config, tmp_path / "data", progress=False)
    before = _shard_keys(out, 2)
    path = shard_path(out, 0)
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    with pytest.raises(ValueError, match="not a readable shard"):
        load_dataset(out)
    generate(config, out, progress=False)
    assert _shard_keys(out, 2) == before and len(load_dataset(out).environments) == 2


def test_ctrl_c_stops_generate_within_seconds_keeping_whole_shards(tmp_path):
    config = dict(
        robot="point2d",
        family="simple2d",
        env_start=0,
        env_stop=20,
        paths_per_env=3,
        time_limit=0.05,
        workers=1,
        seed=5,
        envs_per_shard=1,
    )
    cfg_file = tmp_path / "gen.yaml"
    cfg_file.write_text("\n".join(f"{k}: {v}" for k, v in config.items()))
    out = tmp_path / "data"
    log = tmp_path / "stderr.txt"
    with open(log, "w") as err:
        proc = subprocess.Popen(
            [sys.executable, "-m", "mnp_drake.cli", "generate", "--config", str(cfg_file), "--out", str(out)],
            stdout=subprocess.DEVNULL,
            stderr=err,
        )
    deadline = time.time() + 120
    while not shard_path(out, 0).exists() and time.time() < deadline and proc.poll() is None:
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    t0 = time.time()
    code = proc.wait(timeout=30)
    assert code == 130 and time.time() - t0 < 5, log.read_text()[-2000:]
    assert "interrupted" in log.read_text()
    done = sorted(out.glob("shard_*.npz"))
    assert 1 <= len(done) < 20 and all(shard_is_whole(p) for p in done)


def _interrupt_when(proc: subprocess.Popen, ready, log) -> float:
    """Send Ctrl-C once ``ready()`` holds; return the seconds the process took to exit after it."""
    deadline = time.time() + 120
    while not ready() and time.time() < deadline and proc.poll() is None:
        time.sleep(0.05)
    assert proc.poll() is None, log.read_text()[-2000:]
    proc.send_signal(signal.SIGINT)
    t0 = time.time()
    assert proc.wait(timeout=30) == 130, log.read_text()[-2000:]
    return time.time() - t0


def test_ctrl_c_stops_benchmark_and_train_within_seconds_keeping_what_is_done(tmp_path, tiny_data):
    from mnp_drake.benchmark import load_records

    out, log = tmp_path / "bench", tmp_path / "stderr.txt"
    with open(log, "w") as err:
        proc = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "mnp_drake.cli",
                "benchmark",
                "--robots",
                "point2d",
                "--planners",
                "rrtconnect",
                "--envs",
                "30",
                "--queries",
                "3",
                "--splits",
                "seen",
                "--workers",
                "1",
                "--baseline-time-limit",
                "2",
                "--out",
                str(out),
            ],
            stdout=subprocess.DEVNULL,
            stderr=err,
        )
    records = out / "records.jsonl"
    took = _interrupt_when(proc, lambda: records.exists() and records.read_text().count("\n") >= 1, log)
    assert took < 5 and "interrupted" in log.read_text()
    kept = load_records(records)
    assert 3 <= len(kept) < 90 and len(kept) % 3 == 0  # whole environments only

    run = tmp_path / "run"
    with open(log, "w") as err:
        proc = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "mnp_drake.cli",
                "train",
                "--data",
                str(tiny_data("point2d")),
                "--kind",
                "mnp",
                "--preset",
                "tiny",
                "--epochs",
                "100000",
                "--out",
                str(run),
            ],
            stdout=subprocess.DEVNULL,
            stderr=err,
        )
    took = _interrupt_when(proc, lambda: (run / "last.pt").exists(), log)
    assert took < 5
    assert load_checkpoint(run / "last.pt").data["epoch"] >= 0  # a whole checkpoint of a finished epoch


def test_every_shipped_training_config_reads_as_its_config_type():
    from importlib.resources import files
    from pathlib import Path

    from mnp_drake.serialization import load_yaml
    from mnp_drake.training.generate import GenerateConfig
    from mnp_drake.training.train import TrainConfig

    configs = sorted(Path(str(files("mnp_drake.training"))).joinpath("configs").glob("*.yaml"))
    assert len(configs) > 20
    for path in configs:
        kind = GenerateConfig if path.stem.endswith("_data") else TrainConfig
        assert isinstance(load_yaml(kind, path), kind), (
            path.name
        )  # unknown fields and bad values raise ValueError


def test_refresh_republishes_a_shipped_model_from_the_files_it_ships(tmp_path, monkeypatch):
    import shutil

    import yaml

    import mnp_drake.models
    from mnp_drake.models import installed_robots_dir
    from mnp_drake.training.publish import SIGMA_SCALES, PublishOptions, refresh

    shipped = installed_robots_dir()
    # a copy of the shipped robots/, so that the test leaves the installed one alone; the card's benchmark
    # workers are fresh processes that load point2d from the installed one, so this test asserts what refresh
    # writes, not the card's figures
    robots = tmp_path / "robots"
    shutil.copytree(shipped / "point2d", robots / "point2d")
    shutil.copyfile(shipped / "models.yaml", robots / "models.yaml")
    monkeypatch.setattr(mnp_drake.models, "robots_root", lambda: robots)
    before = yaml.safe_load((robots / "models.yaml").read_text())["models"]["point2d"]
    weights = (robots / "point2d" / before["mnp"]).read_bytes()

    card = refresh("point2d", PublishOptions(tune_envs=1, eval_envs=1, queries=2))
    assert card == robots / "point2d" / "point2d.md"
    text = card.read_text()
    assert (
        "tuned on 1 seen environments x 2 queries" in text and "On 1 unseen environments x 2 queries" in text
    )
    assert (
        f"sampled_passes {before['sampled_passes']}" in text
    )  # tuned under the planner fields it ships with
    after = yaml.safe_load((robots / "models.yaml").read_text())["models"]["point2d"]
    assert (robots / "point2d" / after["mnp"]).read_bytes() == weights
    assert after["sigma_scale"] in SIGMA_SCALES and after["uninformed"]["sigma_scale"] in SIGMA_SCALES
    for kept in ("mpnet", "sampled_passes", "shortcut_steps", "shortest_of", "clipped_last"):
        assert after[kept] == before[kept], kept
    assert {k: after["uninformed"][k] for k in ("step", "sigma")} == {
        k: before["uninformed"][k] for k in ("step", "sigma")
    }
    assert (robots / "point2d" / "point2d_loss.png").is_file()

    sampling = ("sigma_scale", "weight_temperature", "rank_candidates")
    registry = yaml.safe_load((robots / "models.yaml").read_text())
    registry["models"]["point2d"].update(sigma_scale=1.5, weight_temperature=1.0, rank_candidates=False)
    registry["models"]["point2d"]["uninformed"].update(sigma_scale=2.0, rank_candidates=False)
    (robots / "models.yaml").write_text(yaml.safe_dump(registry, sort_keys=False))
    text = refresh(
        "point2d", PublishOptions(tune_envs=1, eval_envs=1, queries=2), keep_sampling=True
    ).read_text()
    kept = yaml.safe_load((robots / "models.yaml").read_text())["models"]["point2d"]
    assert [kept[k] for k in sampling] == [1.5, 1.0, False]
    assert (kept["uninformed"]["sigma_scale"], kept["uninformed"]["rank_candidates"]) == (2.0, False)
    assert (
        "`sigma_scale = 1.5`, `weight_temperature = 1`, `rank_candidates = False`" in text
    )  # and what the rule chose, where it differs
    assert "The rows above use each at its shipped sampling." in text
    with pytest.raises(ValueError, match="name: expected a shipped model"):
        refresh("no_such_model")
    from mnp_drake.cli import main

    assert (
        main(["publish", "--refresh", "--name", "point2d", "--checkpoint", "epoch_001.pt"]) == 2
    )  # misuse: one line, no run
    with pytest.raises(SystemExit):  # a run folder or --refresh, not both
        main(["publish", "--refresh", "--run", str(tmp_path), "--name", "point2d"])
