#!/usr/bin/python3
"""Doxygen input filter for the Markdown pages (docs/Doxyfile.in, FILTER_PATTERNS): what GitHub's Markdown renders and
Doxygen 1.9.4 does not, rewritten for Doxygen only, one line in, one line out (so warnings keep their line numbers):

  $$ ... $$ (display math, over lines)  ->  \\f[ ... \\f]       rendered by MathJax (USE_MATHJAX)
  $ ... $   (inline math)               ->  \\f$ ... \\f$
  a heading that a link (#slug) of the same page points to  ->  the heading with {#slug}, GitHub's id made explicit

Code (fenced blocks and `spans`) is left alone.  Usage: doxygen_md_filter.py FILE (writes to stdout), or
doxygen_md_filter.py --selftest (the rules on a sample; test docs_markdown_filter)."""
import re
import sys


def slug(title):
    """GitHub's heading id: lower case, punctuation dropped, spaces to hyphens"""
    return re.sub(r'[^\w\- ]', '', title.strip().lower()).replace(' ', '-')


def inline_math(text):
    """$...$ -> \\f$...\\f$ outside code spans; $$ is display math and handled by the caller"""
    out, parts = [], re.split(r'(`[^`]*`)', text)
    for k, p in enumerate(parts):
        if k % 2:
            out.append(p)
            continue
        out.append(re.sub(r'(?<![\\$])\$(?!\$)([^$\n]+?)(?<![\\\s])\$(?!\$)', r'\\f$\1\\f$', p))
    return ''.join(out)


def main(path, out=print):
    """the filtered page, line by line, to out (print: the filter; the self-test collects)"""
    lines = open(path, encoding='utf-8').read().split('\n')
    targets = set(re.findall(r'\]\(#([\w\-]+)\)', '\n'.join(lines)))
    fence, display = False, False
    for line in lines:
        if line.lstrip().startswith('```'):
            fence = not fence
            out(line)
            continue
        if fence:
            out(line)
            continue
        if display or '$$' in line:  # display math: toggled by each $$
            pieces = line.split('$$')
            buf = pieces[0] if display else inline_math(pieces[0])
            for p in pieces[1:]:
                buf += '\\f]' if display else '\\f['
                display = not display
                buf += p if display else inline_math(p)
            out(buf)
            continue
        m = re.match(r'^(#{1,6}) +(.*?) *$', line)
        if m and '{#' not in line and slug(m.group(2)) in targets:
            out('%s %s {#%s}' % (m.group(1), inline_math(m.group(2)), slug(m.group(2))))
            continue
        out(inline_math(line))


SAMPLE = ('# Page\n## The table of $x$\nSee [it](#the-table-of-x) and [that](#other).\n$a + b$ and `$HOME` and $5 and $6.\n'
          '$$\nE = m c^2\n$$\n```\n$x$\n```\n### Other\nInline $$y$$ here.')
EXPECT = ('# Page\n## The table of \\f$x\\f$ {#the-table-of-x}\nSee [it](#the-table-of-x) and [that](#other).\n'
          '\\f$a + b\\f$ and `$HOME` and $5 and $6.\n\\f[\nE = m c^2\n\\f]\n```\n$x$\n```\n### Other {#other}\n'
          'Inline \\f[y\\f] here.')


def selftest():
    import os
    import tempfile
    with tempfile.NamedTemporaryFile('w', suffix='.md', delete=False) as f:
        f.write(SAMPLE)
    got = []
    main(f.name, got.append)
    os.unlink(f.name)
    ok = '\n'.join(got) == EXPECT
    if not ok:
        print('got:\n%s\nexpected:\n%s' % ('\n'.join(got), EXPECT))
    print('doxygen_md_filter selftest: %s' % ('PASS' if ok else 'FAIL'))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(selftest() if sys.argv[1:] == ['--selftest'] else main(sys.argv[1]))
