#!/usr/bin/env python3
"""Call graph of a callgrind profile as graphviz dot (gprof2dot is not packaged in Debian 12): one node per function
with its inclusive and self share of the instructions, one edge per call with the callee's inclusive share from that
caller; functions below --node-threshold percent inclusive are left out. Usage:

    callgrind_dot.py callgrind.out [--node-threshold 1.0] [--edge-threshold 0.5] > graph.dot
"""
import argparse
import collections
import html
import re
import sys


def parse(path):
    names = {"fn": {}, "cfn": {}}
    self_cost = collections.Counter()
    calls = collections.Counter()  # (caller, callee) -> inclusive cost of the callee from that caller
    fn = cfn = None
    pending_call = False
    events = None
    total = None

    def name(kind, text):
        m = re.match(r"\((\d+)\)(?:\s+(.*))?", text)
        if not m:
            return text
        table = names["fn"]  # fn, cfn, fi... share one id space per kind in practice; fn and cfn share functions
        if m.group(2) is not None:
            table[m.group(1)] = m.group(2)
        return table.get(m.group(1), text)

    with open(path, errors="replace") as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("events:"):
                events = line.split()[1:]
            elif line.startswith("summary:") or line.startswith("totals:"):
                total = int(line.split()[1])
            elif line.startswith("fn="):
                fn = name("fn", line[3:])
            elif line.startswith("cfn="):
                cfn = name("fn", line[4:])
            elif line.startswith("calls="):
                pending_call = True
            elif line and (line[0].isdigit() or line[0] in "+-*"):
                parts = line.split()
                cost = int(parts[1]) if len(parts) > 1 else 0
                if pending_call:
                    calls[(fn, cfn)] += cost
                    pending_call = False
                else:
                    self_cost[fn] += cost
    return self_cost, calls, total or sum(self_cost.values()), events


def short(fn):
    if fn.startswith("("):  # "(below main)": callgrind's own name, not a signature
        return fn
    fn = re.sub(r"\(anonymous namespace\)::", "", fn)
    fn = re.sub(r"poinsot::", "", fn)
    fn = re.sub(r"std::(__cxx11::)?basic_string<char, std::char_traits<char>, std::allocator<char> >", "std::string", fn)
    # Drop argument lists and template arguments beyond a readable length.
    depth, out = 0, []
    for ch in fn:
        if ch in "<(":
            if depth == 0:
                out.append("<…>" if ch == "<" else "()")
            depth += 1
        elif ch in ">)":
            depth = max(0, depth - 1)
        elif depth == 0:
            out.append(ch)
    s = "".join(out).replace("()()", "()")
    return s if len(s) <= 60 else s[:57] + "…"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("profile")
    ap.add_argument("--node-threshold", type=float, default=1.0)
    ap.add_argument("--edge-threshold", type=float, default=0.5)
    a = ap.parse_args()
    self_cost, calls, total, _ = parse(a.profile)
    inclusive = collections.Counter(self_cost)
    # Inclusive cost of a function: its self cost plus what it spent in callees (recursion is counted once per edge,
    # as callgrind reports it).
    for (caller, callee), c in calls.items():
        if caller != callee:
            inclusive[caller] += c
    keep = {f for f, c in inclusive.items() if 100.0 * c / total >= a.node_threshold}

    def colour(p):
        # Blue (cold) to red (hot) by inclusive share.
        t = min(1.0, p / 100.0) ** 0.5
        r, g, b = int(255 * t), int(80 + 100 * (1 - abs(t - 0.5) * 2)), int(255 * (1 - t))
        return f"#{r:02x}{g:02x}{b:02x}"

    print("digraph callgrind {")
    print('  graph [ranksep=0.25, fontname="Helvetica", fontsize=11];')
    print('  node [shape=box, style="filled,rounded", fontname="Helvetica", fontsize=10, fontcolor=white];')
    print('  edge [fontname="Helvetica", fontsize=9];')
    ids = {f: f"n{i}" for i, f in enumerate(sorted(keep))}
    for f in keep:
        p, s = 100.0 * inclusive[f] / total, 100.0 * self_cost[f] / total
        label = f"{html.escape(short(f))}\\n{p:.1f}% ({s:.1f}% self)"
        print(f'  {ids[f]} [label="{label}", fillcolor="{colour(p)}"];')
    for (caller, callee), c in calls.items():
        p = 100.0 * c / total
        if caller in keep and callee in keep and caller != callee and p >= a.edge_threshold:
            print(f'  {ids[caller]} -> {ids[callee]} [label="{p:.1f}%", penwidth={max(0.5, min(6.0, p / 8)):.2f}];')
    print("}")


if __name__ == "__main__":
    sys.exit(main())
