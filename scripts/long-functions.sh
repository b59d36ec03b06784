#!/usr/bin/env bash
# Lists the functions longer than a limit (default 80 lines, from the signature to the closing
# brace) in C++ and GLSL sources: the project's "small functions" rule (docs/STYLE.md), checked.
#   scripts/long-functions.sh [--limit N] [DIR...]      (default: apps render fusion shaders)
# Prints "LINES  FILE:LINE  NAME", longest first; exits 1 when any is over the limit (for CI).
# A brace matcher, not a compiler: comments, strings and preprocessor lines are skipped; a
# function is a brace block at namespace or class scope whose header ends like a signature;
# lambdas and local classes count toward the function that holds them.
set -euo pipefail
cd "$(dirname "$0")/.."
limit=80
if [[ "${1:-}" == "--limit" ]]; then limit="$2"; shift 2; fi
dirs=("$@")
[[ ${#dirs[@]} -gt 0 ]] || dirs=(apps render fusion shaders)
read -r -d '' program <<'PY' || true
import re, sys

limit = int(sys.argv[1])
SCOPE = re.compile(r'\b(namespace|class|struct|union|enum)\b|extern\s*"C"')
CONTROL = re.compile(r'^(if|for|while|switch|catch|do|else|try)\b')
SIGNATURE = re.compile(r'\)\s*(const|noexcept|override|final|mutable|volatile|&|&&|->\s*[\w:<>,\s*&]+|\s)*$')
INIT_LIST = re.compile(r'\)\s*(noexcept\s*)?:\s*[\w:]+\s*[({]')

def strip(text):
    """Blanks comments, string and character literals and preprocessor lines, keeping newlines."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith('//', i) or (c == '#' and text[text.rfind('\n', 0, i) + 1:i].strip() == ''):
            j = i
            while True:  # a preprocessor line may continue with a backslash
                j = text.find('\n', j)
                if j < 0: j = n; break
                if c == '#' and text[j - 1] == '\\': j += 1; continue
                break
            out.append(re.sub(r'[^\n]', ' ', text[i:j])); i = j
        elif text.startswith('/*', i):
            j = text.find('*/', i + 2); j = n if j < 0 else j + 2
            out.append(re.sub(r'[^\n]', ' ', text[i:j])); i = j
        elif c == 'R' and text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(')' + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r'[^\n]', ' ', text[i:j])); i = j
        elif c in '"\'' and not (c == "'" and i > 0 and text[i - 1].isalnum()):  # 1'000 digit separators
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == '\\' else 1
            out.append(c + ' ' * (min(j, n) - i - 1) + c); i = j + 1
        else:
            out.append(c); i += 1
    return ''.join(out)

def name_of(header):
    m = re.search(r'(~?[\w:]+(?:<[^()]*>)?|operator\s*[^\s(]+)\s*\((?!.*\boperator\b)', header, re.S)
    if m and m.group(1) in ('[', '='): m = None
    lam = re.search(r'([\w:]+)\s*=\s*\[', header)
    if lam: return lam.group(1) + ' (lambda)'
    return m.group(1) if m else header.split('(')[0].split()[-1]

def functions(path):
    text = strip(open(path, encoding='utf-8', errors='replace').read())
    found, header_start, i, n = [], 0, 0, len(text)
    while i < n:
        c = text[i]
        if c in ';}':
            header_start = i + 1
        elif c == '{':
            header = text[header_start:i].strip()
            if SCOPE.search(header) and '(' not in header.split('{')[0]:
                header_start = i + 1  # namespace or class scope: look inside
            elif header and not CONTROL.match(header) and (SIGNATURE.search(header) or INIT_LIST.search(header) or re.search(r'\]\s*\([^()]*\)', header)):
                depth, j = 0, i
                while j < n:
                    depth += {'{': 1, '}': -1}.get(text[j], 0)
                    if depth == 0: break
                    j += 1
                first = text.count('\n', 0, header_start + len(text[header_start:i]) - len(text[header_start:i].lstrip())) + 1
                last = text.count('\n', 0, j) + 1
                found.append((last - first + 1, first, name_of(header)))
                i, header_start = j, j + 1
            else:  # an initializer or other brace block at this scope: skip it whole
                depth, j = 0, i
                while j < n:
                    depth += {'{': 1, '}': -1}.get(text[j], 0)
                    if depth == 0: break
                    j += 1
                i = j  # the header goes on (the declaration ends at its ';')
        i += 1
    return found

over = []
for path in (line.strip() for line in sys.stdin):
    for lines, line, name in functions(path):
        if lines > limit: over.append((lines, f'{path}:{line}', name))
for lines, where, name in sorted(over, reverse=True):
    print(f'{lines:5d}  {where}  {name}')
print(f'{len(over)} function(s) over {limit} lines', file=sys.stderr)
sys.exit(1 if over else 0)
PY
find "${dirs[@]}" -type f \( -name '*.cpp' -o -name '*.h' -o -name '*.comp' -o -name '*.glsl' -o -name '*.frag' -o -name '*.vert' \) |
    sort | python3 -c "$program" "$limit"
