#!/usr/bin/env python3
"""Static instruction mix of the hot loop of every collide_stream kernel in a binary.

    bench/lbm_roofline_loopstat.py build/bench/lbm_roofline [filter]

For each collide_stream<L, Features<...>, T> sweep body (the lambda that parallel_region runs, or
an OpenMP outlined body, GCC naming) it takes the innermost
loop that holds the per-pack prefetches (prefetchw; one pack of cells per iteration) and prints its
instruction count, vector instructions, stack stores of vector registers (spills), other stack
accesses, divisions, square roots and population loads (vector loads from the lattice arrays).
A count, not a timing: it repeats exactly on a loaded machine. Needs objdump and nm.
"""
import re
import subprocess
import sys

FEATURES = re.compile(r"collide_stream<lbm::(\w+), lbm::Features<\(lbm::CollisionModel\)(\d), "
                      r"(\w+), (\w+)>, (\w+)>")
INSN = re.compile(r"\s+([0-9a-f]+):\s+(.*)")
SPILL = re.compile(r"vmov\w*\s+%[xyz]mm\d+,-?0x[0-9a-f]+\(%rsp\)")
POPULATION_LOAD = re.compile(r"\(%r\w+,%r\w+,(1|8)\)")


def hot_loop(binary, start, size):
    text = subprocess.run(["objdump", "-d", "--no-show-raw-insn", binary,
                           f"--start-address={start}", f"--stop-address={start + size}"],
                          capture_output=True, text=True, check=True).stdout
    insns = [(int(m.group(1), 16), m.group(2).strip()) for m in map(INSN.match, text.splitlines())
             if m]
    best = None
    for address, insn in insns:
        jump = re.match(r"j\w+\s+([0-9a-f]+)", insn)
        if not jump or int(jump.group(1), 16) >= address:
            continue
        body = [x for a, x in insns if int(jump.group(1), 16) <= a <= address]
        if any("prefetchw" in x for x in body) and (best is None or len(body) < len(best)):
            best = body
    return best


def main():
    binary = sys.argv[1]
    wanted = sys.argv[2] if len(sys.argv) > 2 else ""
    symbols = subprocess.run(["nm", "-C", "-S", "--defined-only", binary], capture_output=True,
                             text=True, check=True).stdout
    rows = []
    for line in symbols.splitlines():
        m = FEATURES.search(line)
        body_symbol = "_omp_fn" in line or line.endswith("{lambda()#1}::operator()() const")
        if not m or not body_symbol or wanted not in line:
            continue
        address, size = line.split()[:2]
        body = hot_loop(binary, int(address, 16), int(size, 16))
        if not body:
            continue
        model = ["bgk", "trt"][int(m.group(2))]
        name = f"{m.group(1)} {m.group(5)} {model} les={m.group(3)} force={m.group(4)}"

        def count(test):
            return sum(1 for x in body if test(x))

        rows.append(f"{name:44s} {len(body):4d} insns, vector {count(lambda x: 'mm' in x):4d}, "
                    f"spills {count(lambda x: SPILL.match(x) is not None):3d}, "
                    f"other stack {count(lambda x: '(%rsp)' in x and not SPILL.match(x)):3d}, "
                    f"div {count(lambda x: 'div' in x)}, sqrt {count(lambda x: 'sqrt' in x)}, "
                    f"population loads {count(lambda x: POPULATION_LOAD.search(x) is not None and 'mm' in x and 'vmovnt' not in x):3d}")
    print("\n".join(sorted(rows)))


if __name__ == "__main__":
    main()
