#!/usr/bin/env python3
"""The code keeps the house rules a reader relies on: every .cpp of common/, server/ and client-cli/
has a header of its name (main.cpp, the Boost sources compiled once and the CLI's cmd_*.cpp, whose
commands.hpp declares them all, excepted), and no function is longer than 80 lines but the option
tables, which are one declaration per line."""
import os
import re
import sys

root = sys.argv[1]
LIMIT = 80
OPTION_TABLES = {'server/serve_options.cpp': 'add_serve_options', 'client-cli/cli_app.cpp': 'define'}
ctrl = re.compile(r'^\s*(if|for|while|switch|else|do|try|catch|namespace|struct|class|enum|union|extern)\b')
problems = []


def strip(line):
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])*'", "''", line)
    return line.split('//')[0]


def headerless(rel):
    name = os.path.basename(rel)
    if name == 'main.cpp' or rel.startswith('common/boost/') or (rel.startswith('client-cli/') and name.startswith('cmd_')):
        return False
    return not os.path.exists(os.path.join(root, rel[:-4] + '.hpp'))


def long_functions(rel, lines):
    """(length, line number, signature) of each function body longer than LIMIT lines: a line at
    indentation 0 or 2 that ends in '{' after a parenthesis, matched to its closing brace."""
    out, i = [], 0
    while i < len(lines):
        s = strip(lines[i])
        indent = len(lines[i]) - len(lines[i].lstrip())
        opens = s.rstrip().endswith('{') and indent <= 2 and not ctrl.match(s) and '=' not in s.split('(')[0]
        if opens and ('(' in s or ')' in s):
            depth, j = 0, i
            while j < len(lines):
                t = strip(lines[j])
                depth += t.count('{') - t.count('}')
                if depth <= 0:
                    break
                j += 1
            k = i
            while k > 0 and '(' not in strip(lines[k]):
                k -= 1
            if j - i + 1 > LIMIT:
                out.append((j - i + 1, k + 1, lines[k].strip()))
            i = j + 1
            continue
        i += 1
    return out


for top in ['common', 'server', 'client-cli', 'tests']:
    for folder, _, names in os.walk(os.path.join(root, top)):
        for name in sorted(names):
            if not name.endswith(('.cpp', '.hpp')):
                continue
            rel = os.path.relpath(os.path.join(folder, name), root)
            if top != 'tests' and name.endswith('.cpp') and headerless(rel):
                problems.append(f'{rel}: no header {os.path.basename(rel)[:-4]}.hpp beside it')
            lines = open(os.path.join(root, rel), encoding='utf-8', errors='replace').read().split('\n')
            for length, line, signature in long_functions(rel, lines):
                table = OPTION_TABLES.get(rel)
                if table and re.search(r'\b' + table + r'\(', signature):
                    continue
                problems.append(f'{rel}:{line}: {length} lines (at most {LIMIT}): {signature[:80]}')

for p in problems:
    print(p)
print(f'{len(problems)} problem(s)')
sys.exit(1 if problems else 0)
