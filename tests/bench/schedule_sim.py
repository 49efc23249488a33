#!/usr/bin/env python3
"""Scheduling simulation for walker's MPI/OpenMP dynamic scheduling (experiments/CLUSTER.md).

There is no cluster here, so this predicts wall time and parallel efficiency at P workers
(ranks x threads) from measured per-trial costs:

  reproduce: the per-trial wall times ("wall_s") in the checkpoint lines of a full
             `walker reproduce --threads 1 --keep_checkpoint` (and its .fragile checkpoint:
             the fragile rows, a second job list that starts when the first is done);
  records:   the per-level wall times of results/records.json (a records run: 4 ladders
             of optimiser levels; each level = an LHS batch, two concurrent Subplex starts
             whose evaluations are sequential, finalists, a re-evaluation).

Scheduling as walker does it: one trial at a time to the first free worker, in job order
("dynamic"), or longest job first ("ljf", the alternative). A per-dispatch overhead models
rank 0's round trip. Usage:

  tests/bench/schedule_sim.py --reproduce DIR/reproduce.checkpoint.jsonl --records results/records.json
"""
import argparse
import heapq
import json
import math
import os
import sys


def checkpoint_costs(path):
    costs = {}
    with open(path) as f:
        header = json.loads(f.readline())
        for line in f:
            if not line.endswith("\n"):
                break
            j = json.loads(line)
            if "wall_s" not in j:
                sys.exit(f"{path}: record without wall_s (made by an older walker)")
            costs[j["row_index"]] = j["wall_s"]
    rows = header.get("rows", len(costs))
    if len(costs) != rows:
        sys.exit(f"{path}: {len(costs)} of {rows} trials: not a complete run")
    return [costs[i] for i in range(rows)]


def list_schedule(costs, workers, overhead_s, order="dynamic"):
    """Makespan of greedy list scheduling: each free worker takes the next job."""
    jobs = sorted(costs, reverse=True) if order == "ljf" else list(costs)
    free = [0.0] * min(workers, max(1, len(jobs)))
    heapq.heapify(free)
    end = 0.0
    for c in jobs:
        t = heapq.heappop(free) + overhead_s + c
        end = max(end, t)
        heapq.heappush(free, t)
    return end


def simulate_reproduce(stages, workers, overhead_s, order):
    return sum(list_schedule(s, workers, overhead_s, order) for s in stages)


def records_tasks(doc, final_over_search, lhs_share=0.4, local_starts=2, finalists=3):
    """Each ladder as a list of phases; a phase is a list of concurrent chains of task costs
    (an LHS batch = many one-task chains; the local phase = one chain per Subplex start)."""
    ladders = []
    checks = len(doc["settings"].get("check_phases_rad", [0, 0, 0, 0, 0]))
    for rec in doc["records"]:
        phases = []
        for lv in rec["levels"]:
            E = lv["evaluations"]
            T = lv["trials_run"]
            finals = max(0, T - E)  # finalists + re-evaluation trials, at the final length
            c = lv["wall_time_s"] / (E + final_over_search * finals)  # the level ran on 1 thread
            n_lhs = max(1, math.ceil(lhs_share * E))
            per_start = (E - n_lhs) // local_starts
            phases.append([[c] for _ in range(n_lhs)])
            phases.append([[c] * per_start for _ in range(local_starts)])
            f = min(finalists, finals)
            phases.append([[final_over_search * c] for _ in range(f)])
            phases.append([[final_over_search * c] for _ in range(max(0, min(checks, finals - f)))])
        ladders.append((rec["id"], phases))
    return ladders


def simulate_records(ladders, workers, overhead_s, order):
    """Event simulation: ladders run concurrently on one pool of workers; within a ladder the
    phases are sequential, a chain's tasks are sequential, chains of a phase are concurrent."""
    # Ready tasks: (priority key, seq, ladder, chain id, task index)
    state = {}
    ready = []
    seq = 0

    def start_phase(li, now):
        nonlocal seq
        name, phases = ladders[li]
        st = state[li]
        while st["phase"] < len(phases) and not any(phases[st["phase"]]):
            st["phase"] += 1
        if st["phase"] >= len(phases):
            st["done_at"] = now
            return
        chains = phases[st["phase"]]
        st["open"] = len(chains)
        for ci, chain in enumerate(chains):
            key = -chain[0] if order == "ljf" else seq
            heapq.heappush(ready, (key, seq, li, ci, 0))
            seq += 1

    for li in range(len(ladders)):
        state[li] = {"phase": 0, "open": 0, "done_at": None}
        start_phase(li, 0.0)
    free = workers
    running = []  # (end time, ladder, chain, task)
    now = 0.0
    while ready or running:
        while free and ready:
            _, _, li, ci, ti = heapq.heappop(ready)
            cost = ladders[li][1][state[li]["phase"]][ci][ti]
            heapq.heappush(running, (now + overhead_s + cost, li, ci, ti))
            free -= 1
        now, li, ci, ti = heapq.heappop(running)
        free += 1
        chain = ladders[li][1][state[li]["phase"]][ci]
        if ti + 1 < len(chain):
            key = -chain[ti + 1] if order == "ljf" else seq
            heapq.heappush(ready, (key, seq, li, ci, ti + 1))
            seq += 1
        else:
            state[li]["open"] -= 1
            if state[li]["open"] == 0:
                state[li]["phase"] += 1
                start_phase(li, now)
    return max(s["done_at"] for s in state.values())


def critical_path_records(ladders):
    return max(sum(max(sum(ch) for ch in ph) for ph in phases if ph) for _, phases in ladders)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--reproduce", help="checkpoint of a full reproduce (--keep_checkpoint), with wall_s per trial")
    ap.add_argument("--records", help="a records run's records.json (per-level wall times)")
    ap.add_argument("--workers", default="1,2,16,64,256", help="worker counts (ranks x threads)")
    ap.add_argument("--overhead_s", type=float, default=0.002, help="rank 0's cost per trial handed out")
    a = ap.parse_args()
    ps = [int(p) for p in a.workers.split(",")]
    if a.reproduce:
        stages = [checkpoint_costs(a.reproduce)]
        fragile = a.reproduce + ".fragile"
        if os.path.exists(fragile):
            stages.append(checkpoint_costs(fragile))
        work = sum(map(sum, stages))
        longest = max(max(s) for s in stages)
        print(f"reproduce: {sum(map(len, stages))} trials in {len(stages)} job lists "
              f"({' + '.join(str(len(s)) for s in stages)}), {work:.1f} s of work, longest trial {longest:.2f} s")
        print("  workers | dynamic, job order: wall s, efficiency | longest first: wall s, efficiency | bound max(work/P, longest per list)")
        for p in ps:
            w = simulate_reproduce(stages, p, a.overhead_s, "dynamic")
            l = simulate_reproduce(stages, p, a.overhead_s, "ljf")
            bound = sum(max(sum(s) / p, max(s)) for s in stages)
            print(f"  {p:7d} | {w:10.2f} {work / (p * w):6.2f} | {l:10.2f} {work / (p * l):6.2f} | {bound:8.2f}")
    if a.records:
        with open(a.records) as f:
            doc = json.load(f)
        st = doc["settings"]
        ratio = st["final_duration_s"] / st["search_duration_s"]
        ladders = records_tasks(doc, ratio)
        work = sum(sum(sum(ch) for ch in ph) for _, phases in ladders for ph in phases)
        cp = critical_path_records(ladders)
        measured = doc.get("timing", {}).get("wall_time_s")
        print(f"records: {len(ladders)} ladders, {sum(len(p) // 4 for _, p in ladders)} levels, {work:.0f} s of work "
              f"(measured run: {measured:.0f} s on {doc.get('timing', {}).get('threads')} threads); "
              f"critical path {cp:.0f} s (the longest ladder's sequential Subplex steps)")
        print("  workers | dynamic: wall s, efficiency | longest first: wall s, efficiency")
        for p in ps:
            w = simulate_records(ladders, p, a.overhead_s, "dynamic")
            l = simulate_records(ladders, p, a.overhead_s, "ljf")
            print(f"  {p:7d} | {w:8.0f} {work / (p * w):6.2f} | {l:8.0f} {work / (p * l):6.2f}")


if __name__ == "__main__":
    main()
