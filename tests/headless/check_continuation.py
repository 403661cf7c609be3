#!/usr/bin/env python3
"""Save at T and continue (issue 11): for every scenario file and every lesson, at several
times T (before, at and after an event, and off the output grid),
  simulate --until T --save S.json   gives the rows t <= T of the uninterrupted run, and
  simulate --scenario S.json         gives its rows t >= T, byte for byte.
Both robots: the 3-RRR's files (tests/scenarios/rrr, issue 16) continue from their run
snapshot as the five-bar's do.
Usage: check_continuation.py FIVEBAR_HEADLESS SCENARIO_DIR WORK_DIR [--no-lessons]
Prints one 'ok' line per case; exits 1 at the first difference, naming it."""
import json
import os
import subprocess
import sys
from fractions import Fraction

binary, scenario_dir, work = sys.argv[1:4]
with_lessons = '--no-lessons' not in sys.argv[4:]
os.makedirs(work, exist_ok=True)


def run(args):
    p = subprocess.run([binary, 'simulate', *args], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f'FAIL: simulate {" ".join(args)}: exit {p.returncode}: {p.stderr.strip()}')
    return p.stdout


def rows(csv):
    lines = csv.splitlines()
    return lines[0], lines[1:]


def grid(t, dt):
    """t rounded to the dt grid, printed as the shortest decimal."""
    n = round(t / dt)
    return n, repr(n * dt) if abs(n * dt - round(n * dt, 9)) > 1e-12 else f'{round(n * dt, 9):.9g}'


def times(sc):
    dt = sc.get('dt', 0.001)
    duration = sc.get('duration', 20)
    out_dt = sc.get('output_dt', 0.01)
    events = [e['t'] for e in sc.get('events', []) if e['t'] > 0]
    ts = []
    if events:
        te = events[0]
        ts += [te - 3 * dt, te, te + 7 * dt]
    ts += [duration / 2 + dt, out_dt * 3 + 2 * dt if out_dt * 3 + 2 * dt < duration else dt]
    return [t for t in ts if 0 <= t <= duration], dt


cases = []
for name in sorted(os.listdir(scenario_dir)):
    if name.endswith('.json'):
        cases.append(('scenario', os.path.join(scenario_dir, name), name[:-5]))
lessons = subprocess.run([binary, 'lessons'], capture_output=True, text=True, check=True).stdout if with_lessons else ''
for line in lessons.splitlines():
    cases.append(('lesson', line.split('\t')[0], line.split('\t')[0]))

checked = 0
for kind, ref, label in cases:
    src = ['--scenario', ref] if kind == 'scenario' else ['--lesson', ref]
    full_header, full = rows(run(src + ['--csv', '-']))
    if kind == 'lesson':  # the lesson's scenario, as a file, to read its events
        path = os.path.join(work, f'{label}-start.json')
        run(src + ['--until', '0', '--save', path, '--csv', os.devnull])
        with open(path) as f:
            sc = json.load(f)
    else:
        with open(ref) as f:
            sc = json.load(f)
    ts, dt = times(sc)
    for t in ts:
        n, text = grid(t, dt)
        saved = os.path.join(work, f'{label}-at-{n}.json')
        head_header, head = rows(run(src + ['--until', text, '--save', saved, '--csv', '-']))
        cont_header, cont = rows(run(['--scenario', saved, '--csv', '-']))
        tt = float(text)
        want_head = [r for r in full if float(r.split(',', 1)[0]) <= tt + 1e-12]
        want_cont = [r for r in full if float(r.split(',', 1)[0]) >= tt - 1e-12]
        if head_header != full_header or cont_header != full_header:
            sys.exit(f'FAIL: {label} at T = {text}: CSV header differs')
        if head != want_head:
            sys.exit(f'FAIL: {label} at T = {text}: rows up to T differ ({len(head)} vs {len(want_head)})')
        if cont != want_cont:
            bad = next((i for i, (a, b) in enumerate(zip(cont, want_cont)) if a != b), min(len(cont), len(want_cont)))
            sys.exit(f'FAIL: {label} at T = {text}: continued rows differ from row {bad} '
                     f'({len(cont)} vs {len(want_cont)} rows)\n  got  {cont[bad] if bad < len(cont) else "-"}\n'
                     f'  want {want_cont[bad] if bad < len(want_cont) else "-"}')
        checked += 1
    print(f'ok continuation {label}: {len(ts)} times T, rows byte-identical')
if checked == 0:
    sys.exit(f'FAIL: no case checked in {scenario_dir}')
print(f'ok continuation: {checked} cases over {len(cases)} scenarios and lessons')
