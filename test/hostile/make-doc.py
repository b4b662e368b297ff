#!/usr/bin/env python3
"""Builds the verdict table and the summary tables of doc/issue13-audit.md from test/hostile/annotations.tsv and a log of
test/hostile/run.sh (verdicts). Usage: make-doc.py RUNLOG... > table.md (a later log overrides an earlier one per case)"""
import re, sys, os
here = os.path.dirname(os.path.abspath(__file__))
ann = {}
for line in open(os.path.join(here, 'annotations.tsv')):
    if line.startswith('#') or not line.strip():
        continue
    name, cls, cause, what = line.rstrip('\n').split('\t')
    ann[name] = (cls, cause, what)
log = []
for f in sys.argv[1:]:  # later logs override earlier ones
    log += open(f, errors='replace').read().split('\n')
res = {}
cur = None
for l in log:
    m = re.match(r'^(ok|FAIL) +(\S+) \[([^\]]*)\]:(.*)$', l)
    if m:
        cur = m.group(2)
        res[cur] = [m.group(1), m.group(3), m.group(4).strip(), []]
    elif cur and l.startswith('    '):
        res[cur][3].append(l.strip())
def clean(s):
    s = re.sub(r'/tmp/wcsph-hostile\.\w+/[^/]+/case/', '', s)
    s = re.sub(r'/tmp/wcsph-hostile\.\w+/[^/]+/', '<work>/', s)
    s = s.replace('|', '\\|')
    return s[:230]
rows = []
for name in sorted(ann, key=lambda n: (int(ann[n][0]), n)):
    cls, cause, what = ann[name]
    v, info, first, more = res.get(name, ['?', '', 'not run', []])
    if v == 'ok':
        verdict = 'GOOD'
        beh = first
    else:
        verdict = 'BAD'
        probs = [m for m in more if not m.startswith('|') and not m.startswith('stderr was')]
        err = [m[1:].strip() for m in more if m.startswith('|') and m[1:].strip()
               and 'FATAL' not in m and m[1:].strip() != 'wcsph exiting']
        beh = '; '.join(p for p in probs if not p.startswith('stderr lacks'))
        if err:
            beh += ' -- stderr: ' + err[-1] if beh else 'stderr: ' + err[-1]
    rows.append((cls, name, what, verdict, info, clean(beh), cause))
print('| class | input | what it does | verdict | exit, time, peak RSS | current behaviour | root cause |')
print('|---|---|---|---|---|---|---|')
for r in rows:
    print('| %s | `%s` | %s | **%s** | %s | %s | %s |' % (r[0], r[1], r[2].replace('|', '\\|'), r[3], r[4], r[5], r[6]))
n = len(rows); bad = sum(1 for r in rows if r[3] == 'BAD')
print()
print('%d inputs, %d GOOD, %d BAD.' % (n, n - bad, bad))
print()
by = {}
for r in rows:
    by.setdefault(r[0], [0, 0])
    by[r[0]][0] += 1
    by[r[0]][1] += r[3] == 'BAD'
print('| class | inputs | BAD |')
print('|---|---|---|')
for k in sorted(by, key=int):
    print('| %s | %d | %d |' % (k, by[k][0], by[k][1]))
print()
rc = {}
for r in rows:
    if r[3] == 'BAD':
        rc.setdefault(r[6], []).append(r[1])
print('| root cause | BAD inputs |')
print('|---|---|')
for k in sorted(rc, key=lambda s: (int(re.sub(r'\D', '', s) or 0), s)):
    print('| %s | %d: %s |' % (k, len(rc[k]), ', '.join('`%s`' % x for x in rc[k])))
