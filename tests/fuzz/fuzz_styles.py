#!/usr/bin/env python3
"""Seeded fuzzer of our LIGGGHTS styles' input: mutated argument lists and commands between runs.

  fuzz_styles.py generate --seed S --count N --bplbm BIN --out corpus.jsonl
      makes N cases from valid base scripts (fix lb/imb, pair_style bpm/contact, fix bpm/bond,
      compute bpm/bond) by one mutation each (a token dropped, repeated, replaced by NaN, inf,
      a huge, negative or malformed number, an unknown keyword, a truncated list, a command
      between two runs: unfix, region delete, change_box, delete_atoms, a grain moved), runs each
      on 1 rank and records what happened: "error" (an ERROR line) or "accepted" (a clean run).
  fuzz_styles.py replay corpus.jsonl --bplbm BIN [--mpiexec M] [--ranks 1,2] [--jobs 2]
      runs every case on each rank count and fails a case that crashes, hangs, prints NaN/Inf in
      thermo, stops without an ERROR line, or whose outcome differs from the corpus. Prints a JSON
      line (case fuzz_replay, value = inputs tried) and a summary of what was accepted.

A case that crashes, hangs or prints NaN at generation is a defect to fix before the corpus is
kept: `generate` reports those and writes them with expect "defect".
"""
import argparse
import concurrent.futures
import json
import os
import random
import re
import subprocess
import sys
import tempfile
import time

BOX2D = """dimension 2
atom_style granular
atom_modify map array sort 0 0.0
boundary p f p
newton off
communicate single vel yes
units si
region box block 0 4.0e-3 0 2.0e-3 -5.0e-5 5.0e-5 units box
create_box 1 box
region hole block 0.4e-3 0.8e-3 0.8e-3 1.2e-3 INF INF units box
create_atoms 1 single 2.0e-3 1.0e-3 0.0 units box
create_atoms 1 single 3.0e-3 1.0e-3 0.0 units box
set atom * diameter 1.0e-3 density 2500
timestep 1.0e-4
"""

BONDED2D = """dimension 2
atom_style granular
atom_modify map array sort 0 0.0
boundary p p p
newton off
communicate single vel yes
units si
lattice hex 0.001
region box block 0 0.008 0 0.008 -0.0005 0.0005 units box
create_box 1 box
region hole block 0.002 0.003 0.002 0.003 INF INF units box
create_atoms 1 box
set atom * diameter 0.001 density 2500
neighbor 0.0002 bin
neigh_modify delay 0
timestep 2.0e-6
"""

# Each base: the text before the styled lines, the styled lines (command, fixed head tokens,
# argument tokens to mutate), and what follows (runs). Argument lists are valid as given.
BASES = {
    "fix_lb_imb": {
        "preamble": BOX2D,
        "lines": [("fix fluid all lb/imb",
                   "dx 1.0e-4 nu 1.0e-6 rho 1000 dt_lb 1.0e-4 collision trt radius_scale 0.8 "
                   "bc ylo wall bc yhi wall source hole pressure 0.01 ramp 0.001 guard 5")],
        "post": "fix nve all nve/sphere\nfix 2d all enforce2d\n"
                "thermo_style custom step f_fluid[1] f_fluid[2] f_fluid[12]\nthermo 2\n",
        "fixes": ["fluid", "nve"],
    },
    "bpm": {
        "preamble": BONDED2D,
        "lines": [("pair_style bpm/contact", "contact linear kn 1.0e5 kt 5.0e4 friction 0.5"),
                  ("pair_coeff * *",
                   "bond_kn 1.0e5 bond_kt 5.0e4 bond_fn 0.12 bond_fs 0.12 spread weibull 6.0 "
                   "seed 10007"),
                  ("fix store all bpm/bond", "create setup tolerance 1.0e-6")],
        "post": "compute bonds all bpm/bond\nfix nve all nve/sphere\nfix 2d all enforce2d\n"
                "group mover region hole\nvelocity mover set 0.0 0.05 0.0\n"
                "thermo_style custom step ke c_bonds[1] c_bonds[2]\nthermo 2\n",
        "fixes": ["store", "nve"],
    },
}

BAD_NUMBERS = ["nan", "inf", "-inf", "-1", "0", "1e308", "-1e308", "1e-320", "abc", "1-e4",
               "1.0e-4e3", "4294967297", "-4294967297", "2.5", "0x10", "1,5", "+", "."]
BETWEEN_RUNS = [
    "unfix {fix}",
    "region hole delete",
    "change_box all x final 0 {xhi} units box",
    "delete_atoms group all",
    "set atom 1 x {xout}",
    "set atom * diameter 1.0e-2",
]


def is_number(token):
    try:
        float(token)
        return True
    except ValueError:
        return False


def mutate(rng, tokens, base):
    """One mutation of an argument list; returns (kind, tokens, between-runs command or None)."""
    kind = rng.choice(["drop", "repeat", "number", "unknown", "truncate", "swap", "between"])
    t = list(tokens)
    if kind == "drop" and t:
        del t[rng.randrange(len(t))]
    elif kind == "repeat" and len(t) >= 2:
        i = rng.randrange(len(t) - 1)
        t[i + 2:i + 2] = t[i:i + 2]
    elif kind == "number":
        numbers = [i for i, w in enumerate(t) if is_number(w)] or list(range(len(t)))
        if numbers:
            t[rng.choice(numbers)] = rng.choice(BAD_NUMBERS)
    elif kind == "unknown":
        t.insert(rng.randrange(len(t) + 1), rng.choice(["bogus", "DX", "--", "1.0"]))
    elif kind == "truncate" and t:
        t = t[:rng.randrange(len(t))]
    elif kind == "swap" and len(t) >= 2:
        i, j = rng.sample(range(len(t)), 2)
        t[i], t[j] = t[j], t[i]
    elif kind == "between":
        command = rng.choice(BETWEEN_RUNS).format(fix=rng.choice(base["fixes"]), xhi="4.2e-3",
                                                  xout="-1.0")
        return kind, t, command
    return kind, t, None


def make_script(base, line_index, tokens, between):
    out = [base["preamble"]]
    for k, (head, args) in enumerate(base["lines"]):
        out.append(head + " " + (" ".join(tokens) if k == line_index else args))
    out.append(base["post"])
    out.append("run 4")
    if between:
        out.append(between)
        out.append("run 4")
    return "\n".join(out) + "\n"


def run_case(script, bplbm, ranks, mpiexec, timeout=60):
    """Runs a script; returns (outcome, detail): error, accepted, crash, hang, nan, silent."""
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "in.case")
        with open(path, "w") as f:
            f.write(script)
        cmd = [bplbm, "-in", path, "-log", "none"]
        if ranks > 1:
            cmd = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + cmd
        try:
            p = subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=timeout,
                               errors="replace")
        except subprocess.TimeoutExpired:
            return "hang", "no end after %d s" % timeout
    text = p.stdout + p.stderr
    sanitizer = re.search(r"ERROR: (AddressSanitizer|LeakSanitizer).*$|runtime error:.*$", text, re.M)
    if sanitizer:
        return "crash", "sanitizer: " + sanitizer.group(0)[:200]
    error = re.search(r"^ERROR.*$", text, re.M)
    if error:
        return "error", error.group(0)[:300]
    if p.returncode < 0 or p.returncode >= 128 or "Segmentation" in text or "signal" in text:
        return "crash", "exit %d: %s" % (p.returncode, text.strip().splitlines()[-1:])
    if p.returncode != 0:
        return "silent", "exit %d without an ERROR line" % p.returncode
    thermo = "\n".join(l for l in text.splitlines() if re.match(r"^\s+\d+\s", l))
    if re.search(r"\b-?(nan|inf)\b", thermo, re.I):
        return "nan", "NaN/Inf in thermo"
    return "accepted", ""


def generate(args):
    rng = random.Random(args.seed)
    cases = []
    names = sorted(BASES)
    for n in range(args.count):
        name = names[n % len(names)]
        base = BASES[name]
        line_index = rng.randrange(len(base["lines"]))
        tokens = base["lines"][line_index][1].split()
        kind, mutated, between = mutate(rng, tokens, base)
        script = make_script(base, line_index, mutated, between)
        cases.append({"id": "%s-%03d" % (name, n), "base": name, "mutation": kind,
                      "line": base["lines"][line_index][0] + " " + " ".join(mutated),
                      "between": between, "script": script})
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        outcomes = list(pool.map(lambda c: run_case(c["script"], args.bplbm, 1, args.mpiexec),
                                 cases))
    defects = 0
    with open(args.out, "w") as f:
        for case, (outcome, detail) in zip(cases, outcomes):
            case["expect"] = outcome if outcome in ("error", "accepted") else "defect"
            case["detail"] = detail
            defects += case["expect"] == "defect"
            if case["expect"] == "defect":
                print("DEFECT %s (%s): %s\n  %s" % (case["id"], outcome, detail, case["line"]))
            f.write(json.dumps(case) + "\n")
    print("generate: %d cases, %d defects -> %s" % (len(cases), defects, args.out))
    return 1 if defects else 0


def replay(args):
    cases = [json.loads(l) for l in open(args.corpus) if l.strip()]
    ranks = [int(r) for r in args.ranks.split(",")]
    jobs = [(c, r) for c in cases for r in ranks]
    start = time.time()
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        results = list(pool.map(
            lambda cr: run_case(cr[0]["script"], args.bplbm, cr[1], args.mpiexec), jobs))
    failures = []
    counts = {}
    for (case, r), (outcome, detail) in zip(jobs, results):
        counts[outcome] = counts.get(outcome, 0) + 1
        if outcome != case["expect"]:
            failures.append("%s on %d rank(s): expected %s, got %s %s\n  %s" %
                            (case["id"], r, case["expect"], outcome, detail, case["line"]))
    for f in failures:
        print("FAIL " + f)
    accepted = sorted({c["mutation"] for c in cases if c["expect"] == "accepted"})
    print("replay: %d inputs (%d cases x ranks %s): %s; accepted mutations: %s" %
          (len(jobs), len(cases), args.ranks, counts, ", ".join(accepted)))
    line = {"case": "fuzz_replay", "quantity": "inputs", "value": len(jobs),
            "failures": len(failures), "outcomes": counts, "pass": not failures,
            "wall_s": round(time.time() - start, 2),
            "command": "tests/fuzz/fuzz_styles.py replay tests/fuzz/corpus.jsonl --bplbm "
                       "build/bplbm --ranks %s" % args.ranks}
    if os.environ.get("BPLBM_TEST"):
        line["test"] = os.environ["BPLBM_TEST"]
    text = json.dumps(line)
    print(text)
    if os.environ.get("BPLBM_JSONL"):
        with open(os.environ["BPLBM_JSONL"], "a") as f:
            f.write(text + "\n")
    return 1 if failures else 0


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True)
    g = sub.add_parser("generate")
    g.add_argument("--seed", type=int, default=1)
    g.add_argument("--count", type=int, default=100)
    g.add_argument("--out", required=True)
    r = sub.add_parser("replay")
    r.add_argument("corpus")
    r.add_argument("--ranks", default="1,2")
    for q in (g, r):
        q.add_argument("--bplbm", required=True)
        q.add_argument("--mpiexec", default="mpirun")
        q.add_argument("--jobs", type=int, default=2)
    args = p.parse_args()
    return generate(args) if args.command == "generate" else replay(args)


if __name__ == "__main__":
    sys.exit(main())
