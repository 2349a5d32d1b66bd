#!/usr/bin/env python3
"""The README and docs/ hold together: every relative link names a file that exists and, for a
Markdown file, a heading it has (GitHub's anchors); the README stays a front page (at most 250
lines) with its two Quick start commands marked for CI; every doc is linked from the README."""
import os
import re
import sys

root = sys.argv[1]


def slug(heading):
    text = heading.strip().lstrip('#').strip().lower()
    return re.sub(r'[^\w\- ]', '', text).replace(' ', '-')


def anchors(path):
    out, fence = set(), False
    for line in open(path, encoding='utf-8').read().split('\n'):
        if line.startswith('```'):
            fence = not fence
        if not fence and re.match(r'^#{1,6} ', line):
            out.add(slug(line))
    return out


docs = sorted('docs/' + f for f in os.listdir(os.path.join(root, 'docs')) if f.endswith('.md'))
files = ['README.md'] + docs
problems = []
for f in files:
    text = open(os.path.join(root, f), encoding='utf-8').read()
    for m in re.finditer(r'\]\(([^)\s]+)\)', text):
        target = m.group(1)
        if re.match(r'^[a-z]+:', target):
            continue
        path, _, anchor = target.partition('#')
        resolved = os.path.normpath(os.path.join(os.path.dirname(f), path)) if path else f
        if not os.path.exists(os.path.join(root, resolved)):
            problems.append(f'{f}: link to {target}: no file {resolved}')
        elif anchor and resolved.endswith('.md') and anchor not in anchors(os.path.join(root, resolved)):
            problems.append(f'{f}: link to {target}: {resolved} has no heading #{anchor}')

readme = open(os.path.join(root, 'README.md'), encoding='utf-8').read()
lines = readme.count('\n')
if lines > 250:
    problems.append(f'README.md has {lines} lines; it is the front page (at most 250): move the rest to docs/')
for marker in ('<!-- quickstart-command -->', '<!-- test-command -->'):
    if readme.count(marker) != 1:
        problems.append(f'README.md must hold {marker} exactly once (CI reads the command after it)')
for d in docs:
    if d not in readme:
        problems.append(f'README.md links no {d}')

for p in problems:
    print(p)
print(f'{len(files)} files, {len(problems)} problems')
sys.exit(1 if problems else 0)
