import json
from dataclasses import replace

import numpy as np
import pytest

from mnp_drake.benchmark import BenchmarkConfig, load_records, run_benchmark
from mnp_drake.problems import load_problems
from mnp_drake.reports import markdown_tables, write_report


def _config(ckpt, **kw):
    base = dict(
        robots=("point2d",),
        planners=("mnp", "bitstar"),
        splits=("seen", "unseen"),
        envs_per_split=1,
        queries_per_env=2,
        learned_time_limit=5.0,
        baseline_time_limit=2.0,
        models=(("point2d", str(ckpt)),),
        workers=1,
    )
    return BenchmarkConfig(**{**base, **kw})


def test_tiny_benchmark_records_tables_plots_and_resume(tiny_checkpoint, tmp_path):
    config = _config(tiny_checkpoint("point2d"))
    path = run_benchmark(config, tmp_path, progress=False)
    records = load_records(path)
    assert len(records) == 2 * 2 * 2  # 2 environments x 2 queries x 2 planners
    keys = {
        "robot",
        "split",
        "env",
        "query",
        "planner",
        "status",
        "solved",
        "time",
        "length",
        "time_to_threshold",
    }
    assert all(keys <= set(r) for r in records)
    assert {r["split"] for r in records} == {"seen", "unseen"}
    by_query = {}
    for r in records:
        by_query.setdefault((r["env"], r["query"]), {})[r["planner"]] = r
    for pair in by_query.values():
        mnp, bit = pair["mnp"], pair["bitstar"]
        assert mnp["solved"]
        if bit["solved"] and bit["time_to_threshold"] is not None:  # the 110 % rule stopped BIT*
            assert bit["length"] <= 1.1 * mnp["length"] + 1e-9
            assert bit["time"] < config.baseline_time_limit
    assert any(p["bitstar"]["time_to_threshold"] is not None for p in by_query.values())
    tables = write_report(tmp_path).read_text()
    assert "| point2d |" in tables and "MNP(RRT)" in tables and "BIT*" in tables
    assert (tmp_path / "time_point2d.png").stat().st_size > 1000 and (tmp_path / "success.png").exists()
    _check_ompl_logs(tmp_path, records)
    # resume: a torn line (killed while writing) is redone, finished environments are not
    lines = path.read_text().splitlines()
    path.write_text(lines[0] + "\n" + lines[1][: len(lines[1]) // 2])
    first_env = json.loads(lines[0])
    run_benchmark(
        replace(config, workers=config.workers + 1), tmp_path, progress=False
    )  # another number of workers may resume it
    again = path.read_text().splitlines()
    assert len(again) == 2 and json.loads(again[0]) == first_env and len(load_records(path)) == 8
    with pytest.raises(ValueError, match="another config"):
        run_benchmark(_config(tiny_checkpoint("point2d"), queries_per_env=3), tmp_path, progress=False)


def _check_ompl_logs(folder, records):
    """OMPL's own statistics script reads our logs into a Planner Arena database with every run."""
    import sqlite3

    from ompl._benchmark_statistics import readBenchmarkLog

    logs = sorted(folder.glob("*.log"))
    assert [p.name for p in logs] == ["point2d_seen.log", "point2d_unseen.log"]
    db = folder / "benchmark.db"
    readBenchmarkLog(str(db), [str(p) for p in logs], moveitformat=False)
    with sqlite3.connect(db) as conn:
        rows = conn.execute(
            "SELECT plannerConfigs.name, runs.solved, runs.solution_length FROM runs JOIN plannerConfigs ON "
            "runs.plannerid = plannerConfigs.id"
        ).fetchall()
    assert len(rows) == len(records)
    assert {name for name, _, _ in rows} == {"MNP(RRT)", "BIT*"}
    mnp = sorted(r["length"] for r in records if r["planner"] == "mnp")
    assert sorted(length for name, _, length in rows if name == "MNP(RRT)") == pytest.approx(mnp)


def test_invalid_queries_are_counted_apart():
    from mnp_drake.reports import summarize

    base = {"robot": "panda", "split": "file", "planner": "mnp", "env": 0, "length": 1.0, "time": 0.1}
    records = [
        {**base, "query": 0, "status": "solved", "solved": True},
        {**base, "query": 1, "status": "timeout", "solved": False, "length": None},
        {**base, "query": 2, "status": "goal_in_collision", "solved": False, "length": None},
    ]
    entry = summarize(records)[("panda", "file", "mnp")]
    assert entry["runs"] == 2 and entry["invalid"] == 1 and entry["success"] == 0.5
    assert "start or goal is in collision" in markdown_tables(records) and "panda: 1" in markdown_tables(
        records
    )


def test_benchmark_reads_problem_files(tiny_checkpoint, tmp_path):
    from mnp_drake.cli import main

    problems = tmp_path / "p.json"
    assert (
        main(
            ["scene", "--family", "simple2d", "--index", "960", "--queries", "2", "--problems", str(problems)]
        )
        == 0
    )
    config = _config(tiny_checkpoint("point2d"), problems=str(problems), planners=("mnp", "rrtconnect"))
    records = load_records(run_benchmark(config, tmp_path / "out", progress=False))
    assert len(records) == 4 and {r["split"] for r in records} == {"simple2d"}  # problems named simple2d/960
    start = load_problems(problems).problems[0].queries[0].start
    assert start.shape == (2,)


def test_malformed_problem_file_is_rejected_with_the_field(tiny_checkpoint, tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text(
        json.dumps(
            {
                "format": "mnp_drake.problems",
                "version": 1,
                "robot": "point2d",
                "problems": [{"name": "a", "obstacles": [], "queries": [{"start": [0, 0], "goal": [1]}]}],
            }
        )
    )
    with pytest.raises(ValueError, match=r"problems\[0\]\.queries\[0\]\.goal"):
        run_benchmark(
            _config(tiny_checkpoint("point2d"), problems=str(bad)), tmp_path / "out", progress=False
        )


def test_markdown_tables_shape():
    recs = [
        {
            "robot": "point2d",
            "split": "unseen",
            "env": 0,
            "query": q,
            "planner": p,
            "solved": s,
            "time": t,
            "length": length,
        }
        for q, (p, s, t, length) in enumerate([("mnp", True, 0.01, 11.0), ("bitstar", True, 0.5, 10.0)])
    ] + [
        {
            "robot": "point2d",
            "split": "unseen",
            "env": 0,
            "query": 0,
            "planner": "bitstar",
            "solved": True,
            "time": 0.4,
            "length": 10.0,
        },
        {
            "robot": "point2d",
            "split": "unseen",
            "env": 0,
            "query": 1,
            "planner": "mnp",
            "solved": False,
            "time": 1.0,
            "length": None,
        },
    ]
    text = markdown_tables(recs)
    assert "### Success rate: unseen environments" in text
    row = [line for line in text.splitlines() if line.startswith("| point2d")][0]
    assert row == "| point2d | 0.500 | 1.000 |"
    # the first solution is a table of its own; a planner that does not record it shows "-"
    recs[1]["time_to_first_solution"], recs[2]["time_to_first_solution"] = 0.1, 0.3  # the two BIT* runs
    first = markdown_tables(recs).split("### Median time (s) to the first solution")[1]
    assert first.splitlines()[4] == "| point2d | - | 0.2000 |"
    # edge checks count every query, solved or not; records without them show "-"
    assert "| point2d | - | - |" in markdown_tables(recs).split("### Mean edge checks a query")[1]
    for r, n in zip(recs, (10, 40, 30, 50)):
        r["edge_checks"] = n
    mean = markdown_tables(recs).split("### Mean edge checks a query")[1].split("###")[0]
    assert "| point2d | 30.0 | 35.0 |" in mean  # MNP: (10 + 50) / 2 over its solved and failed query
    recs[0]["shortcut_edge_checks"], recs[3]["shortcut_edge_checks"] = (
        6,
        0,
    )  # MNP's; OMPL's planners record none
    searched = (
        markdown_tables(recs).split("### Mean edge checks a query before the shortcutting")[1].split("###")[0]
    )
    assert "| point2d | 27.0 | - |" in searched  # (10 - 6 + 50 - 0) / 2


def test_multimodality_command_writes_its_figure(tiny_checkpoint, tmp_path, capsys):
    from mnp_drake.cli import main

    png = tmp_path / "mm.png"
    argv = [
        "multimodality",
        "--model",
        str(tiny_checkpoint("point2d")),
        "--mpnet-model",
        str(tiny_checkpoint("point2d", "mpnet")),
        "--png",
        str(png),
        "--envs",
        "1",
        "--states",
        "4",
        "--blocked-states",
        "5",
    ]
    assert main(argv) == 0
    assert png.stat().st_size > 1000
    out = capsys.readouterr().out
    rates = [
        float(line.split("rate ")[1].split("%")[0]) for line in out.splitlines() if "collision rate" in line
    ]
    assert len(rates) == 2 and all(0.0 <= r <= 100.0 for r in rates)
    assert "MNP / MPNet:" in out and "blocked states:" in out
    assert "different datasets" not in out  # both tiny models were trained on the same tiny dataset


def test_the_expert_goes_both_ways_round_a_lone_block_and_one_way_where_a_side_is_closed():
    from mnp_drake.collision import make_world
    from mnp_drake.multimodality import expert_sides, study_blocked_states
    from mnp_drake.scenes import Scene, box_obstacle
    from mnp_drake.training.generate import GenerateConfig

    expert = GenerateConfig(
        robot="point2d", family="simple2d", planner="rrtconnect", convergence=None
    ).expert()
    lone = make_world("point2d", Scene((box_obstacle("block", (0.0, 0.0, 0.0), (4.0, 4.0, 2.0)),)))
    against_the_limit = make_world(
        "point2d", Scene((box_obstacle("block", (0.0, 17.5, 0.0), (4.0, 5.0, 2.0)),))
    )  # y 15-20: no way above it
    states = list(study_blocked_states([lone, against_the_limit], 6, seed=1))
    assert [k for k, *_ in states] == [
        k for k, *_ in study_blocked_states([lone, against_the_limit], 6, seed=1)
    ]
    assert {k for k, *_ in states} == {0, 1}
    shares = {
        k: expert_sides(expert, [world], 3, 8, seed=2) for k, world in enumerate((lone, against_the_limit))
    }
    assert shares[0].shape == (3,) and np.all((shares[0] > 0) & (shares[0] <= 0.5))  # symmetric: both ways
    np.testing.assert_array_equal(shares[1], 0.0)  # only below it


def test_multimodality_command_notes_an_mpnet_trained_on_other_paths(tiny_checkpoint, tmp_path, capsys):
    import shutil

    from mnp_drake.checkpoint import load_checkpoint, update_checkpoint
    from mnp_drake.cli import main

    mpnet = tmp_path / "mpnet.pt"
    shutil.copy(tiny_checkpoint("point2d", "mpnet"), mpnet)
    update_checkpoint(mpnet, dataset={**load_checkpoint(mpnet).data["dataset"], "digest": "0" * 64})
    argv = [
        "multimodality",
        "--model",
        str(tiny_checkpoint("point2d")),
        "--mpnet-model",
        str(mpnet),
        "--png",
        str(tmp_path / "mm.png"),
        "--envs",
        "1",
        "--states",
        "2",
        "--blocked-states",
        "2",
    ]
    assert main(argv) == 0
    assert "trained on different datasets" in capsys.readouterr().out
    # a checkpoint has no MPNet beside it: the command asks for one instead of loading the MNP file as an
    # MPNet
    assert main(argv[:3] + argv[5:]) == 2
    err = capsys.readouterr().err
    assert "--mpnet-model:" in err and "Traceback" not in err


def test_paths_round_a_block_on_either_side_are_told_apart_and_the_study_pairs_planned_paths():
    from mnp_drake.multimodality import obstacles_between, path_sides
    from mnp_drake.scenes import box_obstacle, get_family

    block, far = (
        box_obstacle("block", (0.0, 0.0, 0.0), (2.0, 2.0, 1.0)),
        box_obstacle("far", (0.0, 8.0, 0.0), (1.0, 1.0, 1.0)),
    )
    start, goal = [-4.0, 0.0], [4.0, 0.0]
    over = np.array([start, [-2.0, 3.0], [2.0, 3.0], goal])
    under = np.array([start, [-2.0, -3.0], [2.0, -3.0], goal])
    high_over = np.array([start, [-2.0, 4.0], [0.0, 5.0], [2.0, 4.0], goal])
    round_far = np.array([start, [-2.0, 10.0], [2.0, 10.0], goal])
    assert obstacles_between(over, under, [block, far]) == ["block"]
    assert obstacles_between(over, high_over, [block, far]) == []
    assert obstacles_between(under, round_far, [block, far]) == ["block", "far"]
    with pytest.raises(ValueError, match="path_a"):
        obstacles_between(over[:1], under, [block])

    env = get_family("simple2d").indices("unseen")[0]
    rows = path_sides("point2d", [env], 3, time_limit=1.0)
    names = {o.name for o in get_family("simple2d").make(env).obstacles}
    assert rows and all(r.env == env and 0 <= r.query < 3 for r in rows)
    assert all(r.length_ratio > 0.5 and set(r.obstacles_between) <= names for r in rows)
    with pytest.raises(ValueError, match="2-D point"):
        path_sides("link2", [env], 1)


def test_the_study_figure_draws_the_mixture_means_and_mpnets_dropout_free_mean(tmp_path):
    from mnp_drake.collision import make_world
    from mnp_drake.learned_planners import MnpPlanner, MPNetPlanner, NeuralPlannerOptions, Replanner
    from mnp_drake.multimodality import multimodality_figure
    from mnp_drake.pointcloud import sample_surface_points
    from mnp_drake.scenes import get_family

    mnp = MnpPlanner.from_pretrained("point2d", None, NeuralPlannerOptions.from_fields(seed=0))
    mpnet = MPNetPlanner.from_pretrained(
        "point2d", None, NeuralPlannerOptions.from_fields(seed=0, replanner=Replanner.NEURAL)
    )
    figure = multimodality_figure(mnp, mpnet, tmp_path / "mm.png", samples=50)
    assert (tmp_path / "mm.png").stat().st_size > 1000
    assert set(figure.colliding) == {"MNP (mixture density)", "MPNet (MSE, dropout)"}
    assert figure.mnp_means.shape == (len(figure.mnp_weights), 2) and len(figure.mnp_weights) >= 1
    assert np.all(figure.mnp_weights >= 0.01) and figure.mnp_weights.sum() <= 1.0 + 1e-6
    assert np.all(np.abs(figure.mnp_means) <= 20.0) and np.all(np.abs(figure.mpnet_mean) <= 20.0)
    # what was drawn is the networks' own: the mixture's components and MPNet's prediction for the figure's
    # cloud
    world = make_world("point2d", get_family("simple2d").make(get_family("simple2d").indices("unseen")[0]))
    cloud = sample_surface_points(world, 1400, seed=0)
    w, mu, _ = mnp.mixture(cloud, figure.start, figure.goal)
    assert np.allclose(np.sort(figure.mnp_weights), np.sort(w[w >= 0.01]))
    assert np.allclose(
        figure.mnp_means[np.argsort(figure.mnp_weights)],
        mnp.robot.denormalize(mu[w >= 0.01])[np.argsort(w[w >= 0.01])],
    )
    again = mpnet.prediction(cloud, figure.start, figure.goal)
    assert np.allclose(again, figure.mpnet_mean)  # dropout off: the same point on every call
    samples = mpnet.sample_next(cloud, figure.start, figure.goal, 20)
    assert np.ptp(samples, axis=0).max() > 1e-3  # while the dropout samples spread


def test_collision_rate_ratio_and_its_interval_come_from_the_counts():
    from mnp_drake.multimodality import CollisionRates

    rates = CollisionRates(
        np.array([2, 4, 0, 4]),
        np.array([4, 8, 4, 4]),
        np.array([10, 10, 10, 10]),
        np.array([1.0, 2.0, 0.0, 1.0]),
    )
    assert (
        rates.mnp == pytest.approx(0.25)
        and rates.mpnet == pytest.approx(0.5)
        and rates.ratio == pytest.approx(0.5)
    )
    assert rates.colliding_modes == pytest.approx(0.1)
    lo, hi = rates.ratio_interval(resamples=500)
    assert 0.0 <= lo < 0.5 < hi <= 1.0  # the environments disagree (0 to 1), so the interval is wide
    same = CollisionRates(np.array([3, 3, 3]), np.array([6, 6, 6]), np.array([10, 10, 10]), np.zeros(3))
    assert same.ratio_interval(resamples=200) == pytest.approx((0.5, 0.5))


def test_import_mbm_writes_a_problem_file(mbm_root, tmp_path):
    from mnp_drake.cli import main

    out = tmp_path / "mbm.json"
    assert (
        main(
            [
                "import-mbm",
                str(mbm_root / "box"),
                str(mbm_root / "table_pick"),
                "--limit",
                "2",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    problems = load_problems(out)
    assert problems.robot == "panda" and [p.name for p in problems.problems] == [
        "box/0001",
        "box/0002",
        "table_pick/0001",
        "table_pick/0002",
    ]
    assert problems.problems[0].queries[0].start.shape == (7,)
    assert dict(problems.welded_joints) == {
        "panda_finger_joint1": 0.065,
        "panda_finger_joint2": 0.065,
    }  # MotionBenchMaker's opening


def test_collision_rates_count_the_shipped_models_screened_first_tries():
    from mnp_drake.learned_planners import MnpPlanner, MPNetPlanner, NeuralPlannerOptions, Replanner
    from mnp_drake.multimodality import next_configuration_collision_rates, study_worlds
    from mnp_drake.scenes import get_family

    mnp = MnpPlanner.from_pretrained("point2d", None, NeuralPlannerOptions.from_fields(seed=0))
    mpnet = MPNetPlanner.from_pretrained(
        "point2d", None, NeuralPlannerOptions.from_fields(seed=0, replanner=Replanner.NEURAL)
    )
    envs = list(get_family("simple2d").indices("unseen"))[:2]
    worlds, clouds = study_worlds("point2d", envs)
    rates = next_configuration_collision_rates(mnp, mpnet, envs, worlds, clouds, states_per_env=6)
    assert mnp.screens_candidates and rates.screened_hits is not None
    assert rates.states.tolist() == [6, 6]
    for hits in (rates.mnp_hits, rates.mpnet_hits, rates.screened_hits, rates.colliding_mode_weight):
        assert hits.shape == (2,) and np.all((0 <= hits) & (hits <= 6))
    # a next configuration that collides makes its edge collide: the configuration count is the looser reading
    assert rates.configuration_hits.shape == (2, 2)
    assert np.all(rates.configuration_hits <= np.stack([rates.mnp_hits, rates.mpnet_hits], axis=1))
    unscreened = next_configuration_collision_rates(
        mnp.with_options(screen_candidates=False), mpnet, envs, worlds, clouds, states_per_env=6
    )
    assert unscreened.screened_hits is None
    assert (
        unscreened.mnp_hits.tolist() == rates.mnp_hits.tolist()
    )  # counting the first tries leaves the paper's measure's draws alone


def test_a_family_benchmark_plans_with_the_model_shipped_for_that_family(monkeypatch):
    import mnp_drake.benchmark as benchmark
    from mnp_drake.benchmark import run_environment
    from mnp_drake.models import family_model
    from mnp_drake.scenes import get_family
    from mnp_drake.serialization import to_dict

    real, asked = benchmark.make_planner, []

    def make_planner(
        name, *args, model=None, **kwargs
    ):  # the real planners, with the model each was given noted
        asked.append((name, model))
        return real(name, *args, model=model, **kwargs)

    monkeypatch.setattr(benchmark, "make_planner", make_planner)
    config = BenchmarkConfig(
        robots=("panda",),
        family="panda_mbm",
        planners=("uninformed_origin", "rrtconnect"),
        splits=("unseen",),
        envs_per_split=1,
        queries_per_env=1,
        learned_time_limit=0.5,
        baseline_time_limit=0.5,
        workers=1,
    )
    env = next(iter(get_family("panda_mbm").indices("unseen")))
    records = run_environment(to_dict(config), "panda", "unseen", env)
    assert asked == [
        ("uninformed_origin", "panda_mbm"),
        ("rrtconnect", None),
    ]  # not the Panda's default, panda_cubes
    assert [r["planner"] for r in records] == ["uninformed_origin", "rrtconnect"]
    assert family_model("panda", "panda_cubes") == "panda_cubes" and family_model("panda", "simple2d") is None


def test_the_results_page_gathers_the_current_runs_and_the_model_cards(tmp_path, capsys):
    from mnp_drake.cli import main
    from mnp_drake.reports import results_page

    runs = tmp_path / "results"
    (runs / "small").mkdir(parents=True)
    (runs / "small" / "summary.md").write_text("# A run\n\n| a | b |\n|---|---|\n| 1 | 2 |\n")
    (runs / "speed.md").write_text("# Speed\n\ntext\n")
    card = tmp_path / "point2d.md"
    card.write_text(
        "# Model card: point2d\n\n- Data: ...\n- On 20 unseen:\n\n"
        "| planner | success |\n|---|---|\n| MNP | 1.0 |\n"
    )
    page = results_page(runs, [card])
    assert page.index("## Speed") < page.index("## A run") < page.index("### `point2d`")
    assert (
        "(`docs/results/small/summary.md`)" in page and "| MNP | 1.0 |" in page and "- On 20 unseen:" in page
    )
    with pytest.raises(ValueError, match="results_dir"):
        results_page(tmp_path / "empty", [])
    assert main(["report", "--results", str(runs), "--out", str(tmp_path / "results.md")]) == 0
    assert "## A run" in (tmp_path / "results.md").read_text()
    assert main(["planners"]) == 0
    assert "| `mnp` | MNP(RRT) | False | True |" in capsys.readouterr().out
