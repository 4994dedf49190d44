#!/usr/bin/python3
"""The headline figures of one benchmark run, as bench/README.md quotes them.

Reads Google Benchmark's JSON (run with --benchmark_repetitions and
--benchmark_report_aggregates_only, so each case has a median), the peer's JSON
(bench/peers/quarter_car_peer.py) and accuracy.json (afcis_bench
--afcis_peer_out), prints a Markdown table with the issue's targets and writes the
same figures as JSON.

Usage: summarize.py BENCH_JSON PEER_JSON ACCURACY_JSON [--cli-sweep-json FILE] [--out FILE]
Single-threaded cases use the median CPU time per simulation; the sweeps use the
median wall time (they run on several threads).
"""

import argparse
import json
import sys

UNIT = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}


def load_medians(path):
    with open(path) as fh:
        data = json.load(fh)
    cases = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name", "median") != "median":
            continue
        name = b["run_name"] if "run_name" in b else b["name"]
        scale = UNIT[b["time_unit"]]
        sims = b.get("sims", 1.0)
        cases[name] = {"cpu_us": b["cpu_time"] * scale / sims,
                       "real_us": b["real_time"] * scale / sims,
                       "rhs_per_sim": b.get("rhs_per_sim"),
                       "repetitions": b.get("repetitions")}
    return data["context"], cases


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("bench_json")
    ap.add_argument("peer_json")
    ap.add_argument("accuracy_json")
    ap.add_argument("--cli-sweep-json", help="afcis run timings from run_bench.sh")
    ap.add_argument("--out")
    args = ap.parse_args()
    context, c = load_medians(args.bench_json)
    with open(args.peer_json) as fh:
        peer = json.load(fh)
    with open(args.accuracy_json) as fh:
        accuracy_file = json.load(fh)
    accuracy = accuracy_file["max_displacement_error_m"]
    rhs_counts = accuracy_file.get("rhs_per_simulation", {})

    cpu = lambda name: c[name]["cpu_us"]
    rhs_chained = cpu("BM_RightHandSideChained")
    rhs_free = cpu("BM_RightHandSide")
    n_rhs = c["BM_SimulateStreamingMetrics"]["rhs_per_sim"]
    floor_latency = n_rhs * rhs_chained
    floor_throughput = n_rhs * rhs_free
    scalar = {"streaming": cpu("BM_SimulateStreamingMetrics"),
              "reused": cpu("BM_SimulateReusedMetrics"),
              "kernel": cpu("BM_SimulateKernelOnly")}
    batch = {}
    for lanes in (4, 8):
        batch[lanes] = {"streaming": cpu(f"BM_Batch{lanes}/StreamingMetrics"),
                        "reused": cpu(f"BM_Batch{lanes}/ReusedMetrics"),
                        "kernel": cpu(f"BM_BatchKernelOnly<kBatchLanes{lanes}>")}
    sweep = {kind: {jobs: c[f"BM_Sweep1000/{kind}/jobs:{jobs}/real_time"]["real_us"] * 1000 / 1e6
                    for jobs in (1, 2)} for kind in ("Scalar", "Batch8")}
    cvode = {e: cpu(f"BM_SimulateCvode/rtol_exp:{e}") for e in (6, 8, 10)}
    peers = peer["peers"]

    s = {
        "context": {k: context.get(k) for k in ("date", "host_name", "num_cpus", "mhz_per_cpu",
                                                "afcis_build", "library_build_type")},
        "rhs_ns": {"chained": rhs_chained * 1e3, "independent": rhs_free * 1e3},
        "rhs_per_sim": n_rhs,
        "scalar_us": scalar,
        "batch_us": batch,
        "floor_ratio_latency": {k: v / floor_latency for k, v in scalar.items()},
        "floor_ratio_throughput": {k: v / floor_throughput for k, v in scalar.items()},
        "batch_speedup": {lanes: {k: scalar[k] / v for k, v in b.items()}
                          for lanes, b in batch.items()},
        "sweep_1000_s": sweep,
        "sweep_jobs2_speedup": {k: v[1] / v[2] for k, v in sweep.items()},
        "cvode_ms": {e: v / 1e3 for e, v in cvode.items()},
        "accuracy_m": accuracy,
        "rhs_counts": rhs_counts,
        "jet5_us": cpu("BM_SimulateJet5"),
        "stored_trace_us": cpu("BM_SimulateStoredTrace"),
        "nlopt_evaluation_us": cpu("BM_NloptEvaluation"),
        "peer_ms": {k: v["seconds_per_simulation"] * 1e3 for k, v in peers.items()},
        "peer_ratio": {k: v["seconds_per_simulation"] * 1e6 / scalar["streaming"]
                       for k, v in peers.items() if k != "lanes"},
        "peer_lanes_ratio_vs_batch8": peers["lanes"]["seconds_per_simulation"] * 1e6
                                      / batch[8]["streaming"],
        "peer_metrics_agree": peer["metrics_agree"],
        "peer_worst_rel_diff": {k: v["worst_rel_diff"] for k, v in peers.items() if k != "lanes"},
    }

    ok = lambda cond: "met" if cond else "not met"
    f = s["floor_ratio_latency"]
    sp = s["batch_speedup"]
    lines = [
        "| figure | value | target |",
        "|---|---|---|",
        f"| RHS, chained (latency) / independent (throughput) | {rhs_chained * 1e3:.2f} / "
        f"{rhs_free * 1e3:.2f} ns | |",
        f"| scalar, SimulateMetrics (public path) | {scalar['streaming']:.0f} us/sim | |",
        f"| scalar, metric tables reused | {scalar['reused']:.0f} us/sim | |",
        f"| scalar, kernel only | {scalar['kernel']:.0f} us/sim | |",
    ]
    for lanes in (4, 8):
        b = batch[lanes]
        lines.append(f"| batched {lanes} lanes: public-path metrics / tables reused / kernel only | "
                     f"{b['streaming']:.0f} / {b['reused']:.0f} / {b['kernel']:.0f} us/sim | |")
    lines += [
        f"| RHS floor ratio ({n_rhs:.0f} x chained RHS = {floor_latency:.0f} us): public / reused "
        f"/ kernel | {f['streaming']:.2f} / {f['reused']:.2f} / {f['kernel']:.2f} | <= 1.5: "
        f"{ok(f['streaming'] <= 1.5)} / {ok(f['reused'] <= 1.5)} / {ok(f['kernel'] <= 1.5)} |",
        f"| the same against independent RHS ({floor_throughput:.0f} us) | "
        + " / ".join(f"{v:.2f}" for v in s["floor_ratio_throughput"].values()) + " | |",
    ]
    for lanes in (4, 8):
        v = sp[lanes]
        lines.append(f"| batched speed-up, {lanes} lanes: public / reused / kernel | "
                     f"{v['streaming']:.2f} / {v['reused']:.2f} / {v['kernel']:.2f} | >= 2.5: "
                     f"{ok(v['streaming'] >= 2.5)} / {ok(v['reused'] >= 2.5)} / "
                     f"{ok(v['kernel'] >= 2.5)} |")
    for kind, v in sweep.items():
        lines.append(f"| 1000-point sweep, {kind}: --jobs 1 / 2 | {v[1]:.2f} / {v[2]:.2f} s "
                     f"({1000 / v[1]:.0f} / {1000 / v[2]:.0f} points/s), "
                     f"speed-up {v[1] / v[2]:.2f} | >= 1.8: {ok(v[1] / v[2] >= 1.8)} |")
    lines += [
        f"| CVODE rtol 1e-6 / 1e-8 / 1e-10 | {cvode[6] / 1e3:.1f} / {cvode[8] / 1e3:.1f} / "
        f"{cvode[10] / 1e3:.1f} ms/sim | |",
        f"| max displacement error: RK4 2 substeps / CVODE 1e-8 / 1e-10 | "
        f"{accuracy['rk4_substeps_2']:.1e} / {accuracy['cvode_rtol_1e-8']:.1e} / "
        f"{accuracy['cvode_rtol_1e-10']:.1e} m | |",
        f"| CVODE 1e-10 (about RK4's accuracy) / RK4 | {cvode[10] / scalar['streaming']:.0f} x "
        f"slower | |",
        "| right-hand sides per simulation: RK4 2 substeps / CVODE 1e-6 / 1e-8 / 1e-10 | "
        + " / ".join(str(rhs_counts.get(k, "?")) for k in
                     ("rk4_substeps_2", "cvode_rtol_1e-6", "cvode_rtol_1e-8", "cvode_rtol_1e-10"))
        + " | |",
        f"| stored trace / Jet<5> / NLopt evaluation | {s['stored_trace_us']:.0f} / "
        f"{s['jet5_us']:.0f} / {s['nlopt_evaluation_us']:.0f} us | |",
    ]
    for k, v in s["peer_ratio"].items():
        lines.append(f"| peer {k}: {s['peer_ms'][k]:.1f} ms/sim, workbench (public path) "
                     f"faster by | {v:.0f} x | >= 1000: {ok(v >= 1000)} |")
    lines.append(f"| peer numpy over {peers['lanes']['lanes']} lanes: "
                 f"{s['peer_ms']['lanes']:.2f} ms/sim, batched 8 faster by | "
                 f"{s['peer_lanes_ratio_vs_batch8']:.0f} x | |")
    lines.append(f"| peer metrics within 0.5 % (worst rel. diff) | "
                 f"{'yes' if peer['metrics_agree'] else 'NO'} ("
                 + ", ".join(f"{k} {v:.1e}" for k, v in s["peer_worst_rel_diff"].items())
                 + ") | within 0.5 % |")
    cli = args.cli_sweep_json
    if cli:
        try:
            with open(cli) as fh:
                t = json.load(fh)
            s["cli_sweep_572_s"] = t
            lines.append(f"| afcis run sweep_mass_mismatch (572 points): --jobs 1 / 2 | "
                         f"{t['jobs_1']:.2f} / {t['jobs_2']:.2f} s, speed-up "
                         f"{t['jobs_1'] / t['jobs_2']:.2f} | |")
        except FileNotFoundError:
            pass
    print("\n".join(lines))
    if args.out:
        with open(args.out, "w") as fh:
            json.dump(s, fh, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
