#!/usr/bin/env python3
"""A stand-in tvmpc service for launcher tests: takes the common service options, publishes a
real Diagnostics_ heartbeat at 2 Hz on rt/<robot>/diagnostics (through a child
`tvmpc_probe --publish diagnostics --repeat ... --rate 2`, carrying this process's pid), and
misbehaves on request (never heartbeats, exits after a while, ignores SIGTERM, forks a helper
that must be torn down with it). Prints 'fake <name> pid <pid> helper <pid>' at start so tests
can find the processes."""

import argparse
import json
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "..",
                                "deploy", "lib"))
from tvmpc_launch import probe  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--config")
    parser.add_argument("--robot", default="mc")
    parser.add_argument("--domain", type=int, required=True)
    parser.add_argument("--name", required=True, help="service name in the heartbeat")
    parser.add_argument("--silent", action="store_true", help="never send a heartbeat")
    parser.add_argument("--exit-after", type=float, help="exit after this many seconds")
    parser.add_argument("--exit-code", type=int, default=0)
    parser.add_argument("--ignore-sigterm", action="store_true")
    parser.add_argument("--helper", action="store_true",
                        help="fork a long-lived helper process (same process group)")
    args = parser.parse_args()

    if args.ignore_sigterm:
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
    else:
        signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    helper = subprocess.Popen(["sleep", "600"]) if args.helper else None
    print(f"fake {args.name} pid {os.getpid()} helper {helper.pid if helper else 0}", flush=True)
    if args.config:
        print(f"config {args.config}", flush=True)

    build_dir = os.environ.get("TVMPC_BUILD_DIR", "build")
    started = time.monotonic()
    tick = 0
    while True:
        if args.exit_after is not None and time.monotonic() - started >= args.exit_after:
            print(f"fake {args.name} exiting with code {args.exit_code}", flush=True)
            return args.exit_code
        if not args.silent:
            sample = {"tick": tick, "stamp_ns": time.time_ns(), "service_name": args.name,
                      "lifecycle_state": 2, "pid": os.getpid()}
            result = probe.publish(build_dir, args.domain, args.robot, "diagnostics", sample)
            if result.returncode != 0:
                print(f"publish failed: {result.stderr.strip()}", file=sys.stderr, flush=True)
        tick += 1
        time.sleep(0.5)


if __name__ == "__main__":
    sys.exit(main())
