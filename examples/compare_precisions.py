#!/usr/bin/env python3
"""Compare the precisions of one pipeline stage through hensel-lab's JSON output.

Runs `hensel-lab study cancellation --json` and prints, per rung, the digits lost, the
measured cancellation and the certified bound, then asks the question a researcher asks
of a ladder: is the loss a property of the *problem* (the same number of digits lost at
every precision: conditioning) or of the *arithmetic* (more digits lost at lower
precision: instability)?

    python3 examples/compare_precisions.py                       # the paper's Hensel stage
    python3 examples/compare_precisions.py --stage sqf --paper
    python3 examples/compare_precisions.py --stage hensel --expr "(X-1-u)*(X^2+X+1+u^2)" \
        --params u --centre 1 --multiplicity 1

Any option after the script's own is passed to `study cancellation` unchanged. The binary
is `target/release/hensel-lab` if it exists, else `cargo run --release --`.
"""
import json
from decimal import Decimal
import os
import statistics
import subprocess
import sys


def hensel_lab():
    exe = os.path.join(os.path.dirname(__file__), "..", "target", "release", "hensel-lab")
    if os.path.exists(exe):
        return [exe]
    return ["cargo", "run", "--quiet", "--release", "--"]


def main(argv):
    args = argv or ["--stage", "hensel", "--paper", "--order", "6"]
    if not any(a.startswith("--precisions") for a in args):
        args += ["--precisions", "f64,53,64,113,256,1024,ball:53,ball:113,ball:256,q"]
    cmd = hensel_lab() + ["study", "cancellation", "--json"] + args
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        sys.stderr.write(run.stderr)
        return run.returncode
    ladder = json.loads(run.stdout)
    print(f"{ladder['stage']}: {ladder['description']}")
    print(f"reference: {ladder['reference']}, {ladder['outputs']} outputs\n")
    print(f"{'rung':>10} {'bits':>5} {'median lost':>12} {'max lost':>9} {'max cancel':>11} {'max bound':>10}")
    plain = []
    for r in ladder["rungs"]:
        if r["status"] != "ok":
            print(f"{r['rung']:>10}  {r['status']}")
            continue
        coeffs = r["coefficients"]
        # numbers are strings: measures keep exponents beyond the f64 range, so Decimal
        bounds = [Decimal(c["certified_bound"]) for c in coeffs if c["certified_bound"] is not None]
        cancel = r["max_cancellation_digits"]
        median, worst = float(r["median_digits_lost"]), float(r["max_digits_lost"])
        print(
            f"{r['rung']:>10} {r['bits_used']:>5} {median:>12.1f} {worst:>9.1f}"
            f" {'' if cancel is None else f'{float(cancel):.1f}':>11} {f'{max(bounds):.2e}' if bounds else '':>10}"
        )
        if r["rung"] != ladder["reference"] and r["bits_used"] > 0 and not r["rung"].startswith("ball"):
            plain.append((r["bits_used"], worst))
    low = [d for b, d in plain if b <= 64]
    high = [d for b, d in plain if b >= 256]
    if low and high:
        d_low, d_high = statistics.mean(low), statistics.mean(high)
        verdict = (
            "more digits lost at low precision: the arithmetic itself is unstable here"
            if d_low - d_high > 2.0
            else "about the same at every precision: the loss is the problem's conditioning (input rounding amplified)"
        )
        print(f"\nmax digits lost: {d_low:.1f} at <= 64 bits, {d_high:.1f} at >= 256 bits — {verdict}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
