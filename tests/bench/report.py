#!/usr/bin/env python3
"""Report of scripts/bench.sh: one table, and DIR/bench.json, from the figures of one run.

    python3 tests/bench/report.py DIR

Reads DIR/native.json (fivebar_bench --json), DIR/wasm.txt (the table fivebar_bench.js prints
under node: its --json would land in emscripten's in-memory file system), DIR/browser.json
(tests/bench/browser_bench.mjs), DIR/render.txt (fivebar-headless render ... "render-timing:"
line) and DIR/load.txt (uptime before and after). Each row: figure, value, target, pass/fail,
and a baseline measured in the same run where one exists, with value/baseline.
Exit status 0 even when a target is missed: the benchmark is not a test.
"""
import json
import os
import re
import sys


def load_native(path):
    with open(path) as f:
        return {x["name"]: x for x in json.load(f)["figures"]}


def load_table(path):
    """Parses the table fivebar_bench prints: name value unit target ok baseline ratio."""
    out = {}
    with open(path) as f:
        for line in f:
            parts = line.split()
            if len(parts) < 3 or parts[0] == "figure":
                continue
            try:
                value = float(parts[1])
            except ValueError:
                continue
            fig = {"name": parts[0], "value": value, "unit": parts[2], "baseline": 0.0}
            # a baseline column is present when the row has a ratio at its end
            if len(parts) >= 7:
                try:
                    fig["baseline"] = float(parts[-2])
                except ValueError:
                    pass
            out[parts[0]] = fig
    return out


def load_browser(path):
    with open(path) as f:
        return {x["name"]: x for x in json.load(f)["figures"]}


def load_render(path):
    with open(path) as f:
        text = f.read()
    m = re.search(r"render-timing: frames (\d+) first_ms ([\d.]+) median_ms ([\d.]+) mean_ms ([\d.]+) min_ms ([\d.]+)", text)
    if not m:
        return {}
    return {"frames": int(m.group(1)), "first_ms": float(m.group(2)), "median_ms": float(m.group(3)),
            "mean_ms": float(m.group(4)), "min_ms": float(m.group(5))}


def load_kv(path):
    out = {}
    with open(path) as f:
        for line in f:
            parts = line.split()
            if len(parts) == 2:
                out[parts[0]] = {"value": float(parts[1])}
    return out


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else "build/bench"
    rows = []
    missing = []

    def get(src, name, key="value"):
        if name not in src:
            missing.append(name)
            return None
        return src[name].get(key)

    def row(group, name, value, unit, target=None, higher=False, base_name="", base=None, note=""):
        if value is None:
            rows.append({"group": group, "name": name, "value": None, "unit": unit, "target": target,
                         "higher_is_better": higher, "pass": None, "baseline_name": base_name,
                         "baseline": base, "ratio": None, "note": "missing"})
            return
        ok = None
        if target is not None:
            ok = value >= target if higher else value <= target
        ratio = value / base if base not in (None, 0) else None
        rows.append({"group": group, "name": name, "value": value, "unit": unit, "target": target,
                     "higher_is_better": higher, "pass": ok, "baseline_name": base_name, "baseline": base,
                     "ratio": ratio, "note": note})

    nat = load_native(os.path.join(d, "native.json")) if os.path.exists(os.path.join(d, "native.json")) else {}
    was = load_table(os.path.join(d, "wasm.txt")) if os.path.exists(os.path.join(d, "wasm.txt")) else {}
    web = load_browser(os.path.join(d, "browser.json")) if os.path.exists(os.path.join(d, "browser.json")) else {}
    cli = load_kv(os.path.join(d, "cli.txt")) if os.path.exists(os.path.join(d, "cli.txt")) else {}
    ren = load_render(os.path.join(d, "render.txt")) if os.path.exists(os.path.join(d, "render.txt")) else {}

    # ---- simulation (issue 4)
    n_steps = get(nat, "dyn.steps_per_s")
    w_steps = get(was, "dyn.steps_per_s")
    row("sim", "steps/s native, fixed RK4 (PI-D, default model)", n_steps, "steps/s", 1e6, True,
        "naive dynamic-size KKT, native", get(nat, "dyn.steps_per_s", "baseline"))
    row("sim", "steps/s wasm (node), fixed RK4", w_steps, "steps/s", 0.6 * n_steps if n_steps else None, True,
        "native steps/s", n_steps)
    row("sim", "steps/s wasm naive KKT baseline", get(was, "dyn.steps_per_s", "baseline"), "steps/s", None, True,
        "native naive KKT", get(nat, "dyn.steps_per_s", "baseline"))
    row("sim", "wasm / native steps ratio", w_steps / n_steps if n_steps and w_steps else None, "x", 0.6, True)
    n_scen = get(nat, "dyn.scenario_20s_ms")
    w_scen = get(was, "dyn.scenario_20s_ms")
    row("sim", "default scenario 20 s @ 1 kHz, native", n_scen, "ms", 20.0, False)
    row("sim", "default scenario 20 s @ 1 kHz, wasm", w_scen, "ms", 20.0, False, "native", n_scen)
    row("sim", "real-time factor, default scenario, native", 20000.0 / n_scen if n_scen else None, "x", 1000.0, True)
    row("sim", "real-time factor, default scenario, wasm", 20000.0 / w_scen if w_scen else None, "x", 1000.0, True,
        "native", 20000.0 / n_scen if n_scen else None)

    # ---- integrator and command line (issue 14)
    n_adapt = get(nat, "dyn.adaptive_steps_per_s")
    w_adapt = get(was, "dyn.adaptive_steps_per_s")
    row("sim", "steps/s native, adaptive DOPRI5 (default)", n_adapt, "steps/s", 5e5, True,
        "fixed RK4, native", get(nat, "dyn.adaptive_steps_per_s", "baseline"))
    row("sim", "steps/s wasm (node), adaptive DOPRI5", w_adapt, "steps/s", 0.6 * n_adapt if n_adapt else None, True,
        "native", n_adapt)
    row("sim", "energy drift 10 s passive, default tolerance", get(nat, "dyn.energy_drift_passive"), "rel", 1e-10, False,
        "fixed 1 ms RK4", get(nat, "dyn.energy_drift_passive", "baseline"))
    row("sim", "energy drift 10 s violent parallel start", get(nat, "dyn.energy_drift_violent"), "rel", 1e-9, False,
        "fixed 1 ms RK4", get(nat, "dyn.energy_drift_violent", "baseline"))
    sb = get(cli, "simbody_ms")
    row("cli", "simulate 20 s @ 1 kHz end to end, fivebar-headless", get(cli, "cli_headless_ms"), "ms",
        sb / 50.0 if sb else None, False, "Simbody, same run", sb)
    row("cli", "simulate 20 s @ 1 kHz, CPU of both threads (user + sys)", get(cli, "cli_cpu_ms"), "ms", None, False,
        "end to end wall time", get(cli, "cli_headless_ms"),
        note="real-time priority" if get(cli, "realtime_priority") else "normal priority")
    row("cli", "fivebar-headless start-up (lessons, no GL)", get(cli, "headless_startup_ms"), "ms", None, False,
        "render start-up (fivebar-headless-gl --help)", get(cli, "gl_startup_ms"))

    # ---- kinematics (issue 3)
    n_loci = get(nat, "kin.loci_recompute_ms")
    row("kin", "loci + workspace per design change, native", n_loci, "ms", 2.0, False)
    row("kin", "loci + workspace per design change, wasm", get(was, "kin.loci_recompute_ms"), "ms", 4.0, False,
        "native", n_loci)
    n_cfg = get(nat, "kin.fk_ik_jac_ellipses_us")
    row("kin", "FK+IK+Jacobians+ellipses per config, native", n_cfg, "us", 1.0, False)
    row("kin", "FK+IK+Jacobians+ellipses per config, wasm", get(was, "kin.fk_ik_jac_ellipses_us"), "us", None, False,
        "native", n_cfg)
    row("kin", "FK+Jacobians+statics per config, native", get(nat, "kin.fk_jac_statics_us"), "us", 1.0, False)
    row("kin", "closed-form 2x2 SVD, native", get(nat, "kin.svd2_closed_form_ns"), "ns", 100.0, False,
        "Eigen JacobiSVD, native", get(nat, "kin.svd2_closed_form_ns", "baseline"))
    row("kin", "closed-form 2x2 SVD, wasm", get(was, "kin.svd2_closed_form_ns"), "ns", None, False,
        "Eigen JacobiSVD, wasm", get(was, "kin.svd2_closed_form_ns", "baseline"))

    # ---- browser (headless Chromium, swiftshader)
    ff = web.get("web.first_frame_ms")
    phases = web.get("web.first_frame_phases", {}).get("phases", {})
    row("web", "navigation -> first rendered frame (median)", get(web, "web.first_frame_ms"), "ms", 1000.0, False,
        "navigation -> onAppReady", get(web, "web.app_ready_ms"),
        note="samples " + ", ".join(f"{x:.0f}" for x in (ff or {}).get("samples", [])))
    row("web", "CPU per frame median, sim running + loci", get(web, "web.frame_cpu_median_ms"), "ms", 4.0, False,
        "idle, default tab", get(web, "web.frame_cpu_median_idle_ms"))
    row("web", "CPU per frame p95, sim running + loci", get(web, "web.frame_cpu_p95_ms"), "ms", 4.0, False,
        "idle, default tab", get(web, "web.frame_cpu_p95_idle_ms"))
    row("web", "CPU per frame median, sim at 20x speed", get(web, "web.frame_cpu_median_20x_ms"), "ms", 4.0, False,
        "sim running at 1x", get(web, "web.frame_cpu_median_ms"))
    row("web", "frames per second (swiftshader)", get(web, "web.fps"), "fps", None, True)
    row("web", "fivebar.wasm", get(web, "web.wasm_kb"), "KB", None, False)
    row("web", "fivebar.wasm gzip", get(web, "web.wasm_gzip_kb"), "KB", None, False, "raw", get(web, "web.wasm_kb"))
    row("web", "fivebar.js", get(web, "web.js_kb"), "KB", None, False)
    row("web", "fivebar.js gzip", get(web, "web.js_gzip_kb"), "KB", None, False, "raw", get(web, "web.js_kb"))
    row("web", "wasm + js gzip", get(web, "web.wasm_js_gzip_kb"), "KB", 450000 / 1024, False,
        note="budget: 450,000 bytes (issue 12)")

    # ---- headless OSMesa render
    row("render", "OSMesa frame 1280x800 (UI + GL), median", ren.get("median_ms"), "ms", None, False,
        "first frame", ren.get("first_ms"), note=f"{ren.get('frames', 0)} frames, mean {ren.get('mean_ms', 0):.1f}")

    load = ""
    if os.path.exists(os.path.join(d, "load.txt")):
        with open(os.path.join(d, "load.txt")) as f:
            load = " | ".join(line.strip() for line in f if line.strip())

    def fmt(v):
        if v is None:
            return "-"
        a = abs(v)
        return f"{v:.4g}" if a < 1e5 else f"{v:.3e}"

    print(f"== Five-Bar Lab benchmark ({os.cpu_count()} cores; load {load}) ==")
    print(f"{'figure':<46} {'value':>10} {'unit':<8} {'target':>11} {'ok':<5} {'baseline':>10}  {'ratio':>6}  baseline is")
    for r in rows:
        tgt = "-" if r["target"] is None else (">=" if r["higher_is_better"] else "<=") + fmt(r["target"])
        ok = "" if r["pass"] is None else ("pass" if r["pass"] else "FAIL")
        if r["value"] is None:
            ok = "n/a"
        ratio = "" if r["ratio"] is None else f"{r['ratio']:.3g}"
        base = "" if r["baseline"] is None else fmt(r["baseline"])
        print(f"{r['name']:<46} {fmt(r['value']):>10} {r['unit']:<8} {tgt:>11} {ok:<5} {base:>10}  {ratio:>6}  "
              f"{r['baseline_name']}{'  (' + r['note'] + ')' if r['note'] else ''}")
    if phases:
        print("first frame phases (median ms since navigation): " +
              ", ".join(f"{k} {v:.0f}" for k, v in phases.items() if v is not None))
    targets = [r for r in rows if r["target"] is not None]
    failed = [r["name"] for r in targets if r["pass"] is False or r["value"] is None]
    print(f"targets: {len(targets) - len(failed)}/{len(targets)} met" + (f"; missed: {'; '.join(failed)}" if failed else ""))
    with open(os.path.join(d, "bench.json"), "w") as f:
        json.dump({"load": load, "cores": os.cpu_count(), "figures": rows, "first_frame_phases_ms": phases,
                   "targets_met": len(targets) - len(failed), "targets": len(targets), "missing": missing},
                  f, indent=1)
        f.write("\n")
    print(f"written {os.path.join(d, 'bench.json')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
