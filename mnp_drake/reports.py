"""What a benchmark folder's records become: the paper's tables (Markdown), plots (PNG) and OMPL-format
logs."""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np

from mnp_drake import __version__
from mnp_drake.benchmark import INVALID_QUERY, load_records
from mnp_drake.files import atomic_write_text
from mnp_drake.planners import PLANNERS


def _label(name: str) -> str:
    return PLANNERS[name].label if name in PLANNERS else name


def summarize(records: list[dict]) -> dict:
    """(robot, split, planner) → success rate, mean and median time, median time to the first solution (the
    OMPL planners' search before their simplification or further optimization; NaN where a planner does not
    record it), mean length relative to BIT* (on the queries both solved; BIT*(10%) where the run has no plain
    BIT*), the mean and median edge checks a query, the mean edge checks a query before the shortcutting (the
    online planner's search, PathSimplify and repairs: NaN for planners that do not record their
    shortcutting's checks, OMPL's among them) and the mean configurations Drake checked a query (along the
    edges at the edge step, and alone), solved or not (NaN where no record counts them). Queries
    whose start or goal is in collision (possible in problem files) are counted apart as
    ``invalid``, not as failures."""
    table: dict = {}
    names = {r["planner"] for r in records}
    reference = next((n for n in ("bitstar", "bitstar_10", "bitstar_40") if n in names), "bitstar")
    bit = {
        (r["robot"], r["split"], r["env"], r["query"]): r["length"]
        for r in records
        if r["planner"] == reference and r["solved"]
    }
    for key in sorted({(r["robot"], r["split"], r["planner"]) for r in records}):
        every = [r for r in records if (r["robot"], r["split"], r["planner"]) == key]
        rs = [r for r in every if r.get("status") not in INVALID_QUERY]
        solved = [r for r in rs if r["solved"]]
        times = [r["time"] for r in solved]
        first = [r["time_to_first_solution"] for r in solved if r.get("time_to_first_solution") is not None]
        rel = [
            r["length"] / bit[(r["robot"], r["split"], r["env"], r["query"])]
            for r in solved
            if (r["robot"], r["split"], r["env"], r["query"]) in bit
        ]
        checks = [r["edge_checks"] for r in rs if r.get("edge_checks") is not None]
        searched = [
            r["edge_checks"] - r["shortcut_edge_checks"]
            for r in rs
            if r.get("shortcut_edge_checks") is not None
        ]
        configurations = [r["configurations"] for r in rs if r.get("configurations") is not None]
        table[key] = {
            "runs": len(rs),
            "invalid": len(every) - len(rs),
            "success": len(solved) / len(rs) if rs else float("nan"),
            "mean_time": float(np.mean(times)) if times else float("nan"),
            "median_time": float(np.median(times)) if times else float("nan"),
            "median_first_solution": float(np.median(first)) if first else float("nan"),
            "relative_length": float(np.mean(rel)) if rel else float("nan"),
            "mean_edge_checks": float(np.mean(checks)) if checks else float("nan"),
            "median_edge_checks": float(np.median(checks)) if checks else float("nan"),
            "mean_edge_checks_before_shortcut": float(np.mean(searched)) if searched else float("nan"),
            "mean_configurations": float(np.mean(configurations)) if configurations else float("nan"),
        }
    return table


def _pooled_success(entries: list[dict]) -> float:
    """Success over every split's valid runs together (a problem file's splits are its sets); NaN for none."""
    runs = sum(e["runs"] for e in entries)
    return sum(e["success"] * e["runs"] for e in entries if e["runs"]) / runs if runs else float("nan")


def markdown_tables(records: list[dict]) -> str:
    """The paper's three tables (success rate, mean time, relative length) per split, with the median time,
    the median time to the first solution and the edge checks a query (the learning's cost measure), planners
    as columns."""
    summary = summarize(records)
    planners = [p for p in PLANNERS if any(k[2] == p for k in summary)]
    robots = sorted({k[0] for k in summary})
    out = []
    for split in sorted({k[1] for k in summary}):
        for metric, title, fmt in (
            ("success", "Success rate", "{:.3f}"),
            ("mean_time", "Mean planning time (s) of solved queries", "{:.4f}"),
            ("median_time", "Median planning time (s) of solved queries", "{:.4f}"),
            (
                "median_first_solution",
                "Median time (s) to the first solution of solved queries (OMPL planners: the search alone)",
                "{:.4f}",
            ),
            ("relative_length", "Mean path length relative to BIT*", "{:.3f}"),
            ("mean_edge_checks", "Mean edge checks a query (solved or not)", "{:.1f}"),
            ("median_edge_checks", "Median edge checks a query (solved or not)", "{:.1f}"),
            (
                "mean_edge_checks_before_shortcut",
                "Mean edge checks a query before the shortcutting (solved or not; the "
                "planners of this project's online planner)",
                "{:.1f}",
            ),
            (
                "mean_configurations",
                "Mean configurations Drake checked a query, along edges and alone (solved or not)",
                "{:.0f}",
            ),
        ):
            out.append(f"### {title}: {split} environments\n")
            out.append("| robot | " + " | ".join(_label(p) for p in planners) + " |")
            out.append("|---" * (len(planners) + 1) + "|")
            for robot in robots:
                cells = []
                for p in planners:
                    entry = summary.get((robot, split, p))
                    cells.append(
                        "-" if entry is None or np.isnan(entry[metric]) else fmt.format(entry[metric])
                    )
                out.append(f"| {robot} | " + " | ".join(cells) + " |")
            out.append("")
        invalid = {k[0]: v["invalid"] for k, v in summary.items() if k[1] == split and v["invalid"]}
        if invalid:
            out.append(
                "Queries left out above because their start or goal is in collision for our robot "
                f"({split}): "
                "" + ", ".join(f"{robot}: {n}" for robot, n in sorted(invalid.items())) + "\n"
            )
    return "\n".join(out)


def plot_results(records: list[dict], out_dir: str | Path) -> list[Path]:
    """time_<robot>.png (planning-time distributions per planner, log scale) and success.png."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    written = []
    summary = summarize(records)
    robots = sorted({r["robot"] for r in records})
    planners = [p for p in PLANNERS if any(r["planner"] == p for r in records)]
    for robot in robots:
        fig, ax = plt.subplots(figsize=(7, 4))
        data = [
            [r["time"] for r in records if r["robot"] == robot and r["planner"] == p and r["solved"]]
            or [np.nan]
            for p in planners
        ]
        ax.boxplot(data, showfliers=True)
        ax.set_xticks(range(1, len(planners) + 1), [_label(p) for p in planners], rotation=20)
        ax.set_yscale("log")
        ax.set_ylabel("planning time of solved queries (s)")
        ax.set_title(f"{robot}: planning time")
        path = out_dir / f"time_{robot}.png"
        fig.savefig(path, dpi=110, bbox_inches="tight")
        plt.close(fig)
        written.append(path)
    fig, ax = plt.subplots(figsize=(8, 4))
    width = 0.8 / max(len(planners), 1)
    for i, p in enumerate(planners):
        vals = [
            _pooled_success([v for k, v in summary.items() if (k[0], k[2]) == (robot, p)]) for robot in robots
        ]
        ax.bar(np.arange(len(robots)) + i * width, vals, width, label=_label(p))
    ax.set_xticks(np.arange(len(robots)) + 0.4 - width / 2, robots)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("success rate")
    ax.legend(fontsize=7, ncols=3)
    path = out_dir / "success.png"
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    written.append(path)
    return written


_STATUS_ORDER = ("solved", "start_in_collision", "goal_in_collision", "timeout", "infeasible_path", "failed")
_LOG_PROPERTIES = (
    ("time REAL", lambda r: r["time"]),
    ("solved BOOLEAN", lambda r: int(r["solved"])),
    ("status ENUM", lambda r: _STATUS_ORDER.index(r["status"])),
    ("solution length REAL", lambda r: r["length"]),
    ("solution segments INTEGER", lambda r: None if r["waypoints"] is None else r["waypoints"] - 1),
    ("time to first solution REAL", lambda r: r["time_to_first_solution"]),
    ("network calls INTEGER", lambda r: r["network_calls"]),
    ("collision checks INTEGER", lambda r: r["collision_checks"]),
    ("edge checks INTEGER", lambda r: r.get("edge_checks")),
    ("configuration checks INTEGER", lambda r: r.get("config_checks")),
    ("configurations checked INTEGER", lambda r: r.get("configurations")),
    ("collision time REAL", lambda r: r["collision_time"]),
    ("replanned segments INTEGER", lambda r: r["replanned_segments"]),
)


def write_ompl_logs(records: list[dict], config: dict, out_dir: str | Path) -> list[Path]:
    """One OMPL benchmark log per (robot, split) experiment, in the format of OMPL's Benchmark class
    (``ompl_benchmark_statistics <robot>_<split>.log -d benchmark.db`` turns them into a Planner Arena
    database). Each query of each environment is one run of every planner."""
    out_dir = Path(out_dir)
    written = []
    learned_limit, baseline_limit = (
        config.get("learned_time_limit", 0.0),
        config.get("baseline_time_limit", 0.0),
    )
    for robot, split in sorted({(r["robot"], r["split"]) for r in records}):
        rs = [r for r in records if (r["robot"], r["split"]) == (robot, split)]
        planners = list(dict.fromkeys(r["planner"] for r in rs))
        runs = len(rs) // max(len(planners), 1)
        lines = [
            f"mnp_drake version {__version__}",
            f"Experiment {robot}_{split}",
            "Running on localhost",
            f"Starting at {time.strftime('%Y-%m-%d %H:%M:%S')}",
            "<<<|",
            json.dumps(config),
            "|>>>",
            f"{config.get('seed', 0)} is the random seed",
            f"{max(learned_limit, baseline_limit):g} seconds per run",
            "0 MB per run",
            f"{runs} runs per planner",
            f"{sum(r['time'] for r in rs):.6f} seconds spent to collect the data",
            "1 enum type",
            "status|" + "|".join(_STATUS_ORDER),
            f"{len(planners)} planners",
        ]
        for planner in planners:
            mine = sorted((r for r in rs if r["planner"] == planner), key=lambda r: (r["env"], r["query"]))
            limit = learned_limit if planner in PLANNERS and PLANNERS[planner].learned else baseline_limit
            lines += [
                _label(planner),
                "1 common properties",
                f"time_limit REAL = {limit:g}",
                f"{len(_LOG_PROPERTIES)} properties for each run",
            ]
            lines += [name for name, _ in _LOG_PROPERTIES]
            lines.append(f"{len(mine)} runs")
            for r in mine:
                values = [value(r) for _, value in _LOG_PROPERTIES]
                lines.append(
                    "".join(
                        ("" if v is None else f"{v:.9g}" if isinstance(v, float) else str(v)) + "; "
                        for v in values
                    )
                )
            lines.append(".")
        path = out_dir / f"{robot}_{split}.log"
        atomic_write_text(path, "\n".join(lines) + "\n")
        written.append(path)
    return written


def write_report(out_dir: str | Path) -> Path:
    """tables.md, the PNG plots and the OMPL-format .log files of a benchmark folder, from its records."""
    out_dir = Path(out_dir)
    records = load_records(out_dir / "records.jsonl")
    if not records:
        raise ValueError(f"{out_dir}: no benchmark records yet")
    tables = out_dir / "tables.md"
    atomic_write_text(tables, markdown_tables(records))
    plot_results(records, out_dir)
    header = out_dir / "benchmark.json"
    write_ompl_logs(records, json.loads(header.read_text()) if header.exists() else {}, out_dir)
    return tables


def results_page(results_dir: str | Path, cards: list[Path]) -> str:
    """The results page: every current run under ``results_dir`` (each Markdown page there and each run
    folder's ``summary.md``) and the unseen-environment table of each model card in ``cards``, headings
    demoted one level under the page's header. ValueError when there is nothing to show."""
    results_dir = Path(results_dir)
    pages = sorted(results_dir.glob("*.md")) + sorted(results_dir.glob("*/summary.md"))
    if not pages and not cards:
        raise ValueError(f"results_dir: no summary.md or .md page under {results_dir}")
    out = [
        "# Results",
        "",
        "Generated by `mnp-drake report` from the runs in `docs/results/` and the model cards in `robots/`; "
        "do not",
        "edit by hand. Each section names the command that made it. Every run is on one 2-core x86-64 CPU "
        "with no",
        "GPU; compare times within one run only (runs were made on different days, some beside other jobs).",
        "",
    ]
    for page in pages:
        out += [
            _demoted(page.read_text()).rstrip(),
            "",
            f"(`docs/results/{page.relative_to(results_dir)}`)",
            "",
        ]
    if cards:
        out += ["## The shipped models, from their cards", ""]
    for card in cards:
        out += [
            f"### `{card.stem}` (`robots/{card.parent.name}/{card.name}`)",
            "",
            *_first_table(card.read_text()),
            "",
        ]
    return "\n".join(out).rstrip() + "\n"


def _demoted(text: str) -> str:
    return "\n".join("#" + line if line.startswith("#") else line for line in text.splitlines())


def _first_table(text: str) -> list[str]:
    """The first Markdown table of ``text`` with the non-empty line just before it (its caption)."""
    lines = text.splitlines()
    start = next((i for i, line in enumerate(lines) if line.startswith("|")), None)
    if start is None:
        return []
    end = next((i for i in range(start, len(lines)) if not lines[i].startswith("|")), len(lines))
    above = [line for line in lines[:start] if line.strip()]
    caption = above[-1:] if above and not above[-1].startswith("#") else []
    return [*caption, "", *lines[start:end]] if caption else lines[start:end]
