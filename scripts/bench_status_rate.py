#!/usr/bin/env python3
"""Status rate against the control tick: tactusd (real time, the simulated bench) with
lcm.status_rate_hz at 20, 100 and 500 Hz, the same session in each (enable, acquire, then
idle), and what the loop measured: wake-up latency and compute per tick, p50 and p99, and
overruns, beside the status rate a client received. docs/benchmarks.md keeps the numbers.

  .venv/bin/python scripts/bench_status_rate.py [--build build] [--rates 20 100 500]
                                                [--idle-s 10] [--url URL]

Run it on a quiet machine, as root (SCHED_FIFO, locked memory) for the daemon's real timing.
"""
import argparse
import pathlib
import re
import signal
import subprocess
import sys
import tempfile
import time

import tactus

ROOT = pathlib.Path(__file__).resolve().parent.parent


def run(build, rate, idle_s, url):
    config = ROOT / "config" / f".bench_status_{rate}.yaml"
    text = (ROOT / "config" / "tactusd.yaml").read_text()
    text, n = re.subn(r"(?m)^  status_rate_hz: \S+", f"  status_rate_hz: {rate}", text)
    if n != 1:
        raise SystemExit("bench_status_rate: no lcm.status_rate_hz line in config/tactusd.yaml")
    config.write_text(text)
    log = tempfile.TemporaryFile()
    daemon = subprocess.Popen([str(build / "apps/tactusd/tactusd"), "--config", str(config),
                               "--lcm-url", url], stdout=log, stderr=subprocess.STDOUT)
    try:
        time.sleep(1.0)
        with tactus.Client(url) as hand:
            hand.enable()
            s = hand.acquire(wait_s=60)
            if s.state != "idle":
                raise SystemExit(f"bench_status_rate: acquire ended {s.state}: {s.fault_text}")
            first = hand.status()
            n0 = hand.status_count
            time.sleep(idle_s)
            last = hand.status()
            received = hand.status_count - n0
        measured = received / ((last.tick - first.tick) / 1000.0)
        daemon.send_signal(signal.SIGTERM)
        daemon.wait(timeout=10)
        loop = last.loop
        return {"rate": rate, "measured": measured, "ticks": loop["ticks"],
                "overruns": loop["overruns"], "wake_p50_us": loop["wake_p50_ns"] / 1e3,
                "wake_p99_us": loop["wake_p99_ns"] / 1e3,
                "compute_p50_us": loop["compute_p50_ns"] / 1e3,
                "compute_p99_us": loop["compute_p99_ns"] / 1e3}
    finally:
        if daemon.poll() is None:
            daemon.kill()
        config.unlink()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--rates", type=float, nargs="+", default=[20, 100, 500])
    ap.add_argument("--idle-s", type=float, default=10.0)
    ap.add_argument("--url", default="udpm://239.255.76.67:7667?ttl=0")
    a = ap.parse_args()
    rows = [run(pathlib.Path(a.build), r if r != int(r) else int(r), a.idle_s, a.url)
            for r in a.rates]
    print("| status_rate_hz | received [Hz] | ticks | overruns | wake p50 / p99 [µs] | "
          "compute p50 / p99 [µs] |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['rate']} | {r['measured']:.2f} | {r['ticks']} | {r['overruns']} | "
              f"{r['wake_p50_us']:.0f} / {r['wake_p99_us']:.0f} | "
              f"{r['compute_p50_us']:.1f} / {r['compute_p99_us']:.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
