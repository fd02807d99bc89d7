#!/usr/bin/env python3
"""How much of a run's CPU time runs in parallel: the scheduler's view.

    sudo scripts/thread_split.py [--warm S] [--span S] -- build/tribbles --headless ... --frames 600

Starts the command, waits --warm seconds (start-up: shader compiles, hair
layout), records the kernel's sched_switch/sched_wakeup events system-wide
for --span seconds with `perf` (linux-perf; needs root or
perf_event_paranoid -1), stops the command and splits each of its threads'
CPU time by how many of its other threads were ready (running or waiting
for a CPU) meanwhile. CPU time run while no other thread was ready is the
serial part: nothing else of the process could have used the second core.
That split barely moves with the machine's load, unlike wall time.
"""
import argparse
import collections
import os
import re
import subprocess
import sys
import tempfile
import time

SWITCH = re.compile(r'prev_comm=(.*?) prev_pid=(\d+) prev_prio=\d+ prev_state=(\S+) ==> next_comm=(.*?) next_pid=(\d+)')
WAKEUP = re.compile(r'comm=(.*?) pid=(\d+) prio')
STAMP = re.compile(r'\s(\d+\.\d+):\s')


class Split:
    """Thread states from the events, and CPU time by the others ready."""

    def __init__(self, tids):
        self.tids = tids
        self.state = {}  # tid -> 'run' | 'ready' | 'sleep'; unknown until its first event
        self.names = {}
        self.cpu = collections.defaultdict(float)    # (name, others ready) -> seconds
        self.ready = collections.defaultdict(float)  # threads ready -> wall seconds
        self.last = None

    def advance(self, t):
        if self.last is not None:
            dt = t - self.last
            ready = [x for x, s in self.state.items() if s != 'sleep']
            self.ready[len(ready)] += dt
            for x, s in self.state.items():
                if s == 'run':
                    self.cpu[(self.names[x], len(ready) - 1)] += dt
        self.last = t

    def event(self, line):
        stamp = STAMP.search(line)
        if not stamp:
            return
        t = float(stamp.group(1))
        if 'sched_switch' in line and (m := SWITCH.search(line)):
            prev, prev_state, nxt = int(m.group(2)), m.group(3), int(m.group(5))
            if prev not in self.tids and nxt not in self.tids:
                return
            self.advance(t)
            if prev in self.tids:
                self.names[prev] = m.group(1)
                self.state[prev] = 'ready' if prev_state.startswith('R') else 'sleep'
            if nxt in self.tids:
                self.names[nxt] = m.group(4)
                self.state[nxt] = 'run'
        elif 'sched_wakeup' in line and (m := WAKEUP.search(line)):
            x = int(m.group(2))
            if x in self.tids:
                self.advance(t)
                self.names[x] = m.group(1)
                if self.state.get(x) != 'run':
                    self.state[x] = 'ready'

    def report(self):
        total = sum(self.cpu.values()) or 1.0
        print(f"CPU time of the process's threads by how many of its others were ready (total {total:.2f} s):")
        for (name, others), s in sorted(self.cpu.items()):
            print(f"  {name:14s} others ready {others}: {s:7.3f} s ({100 * s / total:4.1f}%)")
        alone = sum(s for (_, others), s in self.cpu.items() if others == 0)
        print(f"serial (run while no other thread was ready): {100 * alone / total:.1f}% of the CPU time")
        wall = sum(self.ready.values()) or 1.0
        print("wall time by threads ready: " +
              ", ".join(f"{n}: {100 * s / wall:.1f}%" for n, s in sorted(self.ready.items())))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--warm', type=float, default=8.0, help='seconds before recording (default 8)')
    ap.add_argument('--span', type=float, default=10.0, help='seconds recorded (default 10)')
    ap.add_argument('command', nargs=argparse.REMAINDER)
    a = ap.parse_args()
    command = a.command[1:] if a.command[:1] == ['--'] else a.command
    if not command:
        ap.error('no command')
    app = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, 'sched.data')
        time.sleep(a.warm)
        subprocess.run(['perf', 'record', '-q', '-a', '-e', 'sched:sched_switch', '-e', 'sched:sched_wakeup',
                        '-o', data, '--', 'sleep', str(a.span)], check=True, stderr=subprocess.DEVNULL)
        tids = {int(t) for t in os.listdir(f'/proc/{app.pid}/task')}
        app.terminate()
        app.wait()
        script = subprocess.run(['perf', 'script', '-i', data, '-F', 'comm,tid,time,event,trace'],
                                check=True, capture_output=True, text=True).stdout
    split = Split(tids)
    for line in script.splitlines():
        split.event(line)
    split.report()
    return 0


if __name__ == '__main__':
    sys.exit(main())
