#!/usr/bin/env python3
"""check_docblocks.py -- every public function of Rift has a doc block (python3, standard library only).

The public functions are those declared PETSC_EXTERN in the installed headers: every *.h of include/ (the
install rule of CMakeLists.txt installs include/ with the pattern *.h).  For each one the checker finds its
definition under src/ and requires, directly above it (blank lines allowed), a Doxygen block /** ... */ with

  - @brief NAME - one sentence
  - @param[in] / @param[out] / @param[in,out] for every parameter, with the names of the header declaration
    (which must name every parameter and write it as the definition does, function pointers' inner parameter
    names included: Doxygen matches the declaration with the documented definition by that text)
  - a statement of collectivity: @par Collective, @par Logically collective or @par Not collective
  - @par Options Database Keys (write "none" where there are none)
  - @par Level, followed by beginner, intermediate, advanced or developer
  - @see (or @sa) with related functions

With --types it also requires one doc block per scene, physics, TS and TSAdapt type: every folder of
src/scene/impls, src/physics/impls, src/ts/impls and src/ts/adapt/impls holds a /** ... */ block with
@def NAME (NAME a macro of a public header, e.g. RIFTSCENETANK) and @par Level.

Exit status 0 when all is documented (then --stamp FILE is written), 1 with one line per offender
(file:line: function: what is missing), 2 on a usage error.  --selftest runs the checker on the fixture in
tests/docblocks_fixture (one function documented, others with a missing block or missing pieces) and
exits 0 only if exactly the expected problems are found: the check itself can fail.

Usage:
  check_docblocks.py --root DIR [--types] [--stamp FILE] [-q]
  check_docblocks.py --include DIR --src DIR [--types] [--stamp FILE] [-q]
  check_docblocks.py --selftest
"""

import argparse
import os
import re
import sys

LEVELS = ("beginner", "intermediate", "advanced", "developer")
QUALIFIERS = {"const", "volatile", "struct", "enum", "union", "unsigned", "signed", "restrict", "register", "__restrict"}
TYPE_DIRS = ("src/scene/impls", "src/physics/impls", "src/ts/impls", "src/ts/adapt/impls")


def strip_comments(text, spans=None):
    """The text with comments and string/char literals blanked (newlines kept, so offsets and lines stay);
    the (start, end) offsets of the /* */ comments are appended to spans."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c == "/" and i + 1 < n and text[i + 1] == "*":
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            if spans is not None:
                spans.append((i, j))
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c == "/" and i + 1 < n and text[i + 1] == "/":
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + " " * (j - i - 2) + (c if j - i >= 2 else ""))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def matching_paren(text, i):
    """Index of the ')' closing the '(' at text[i], or -1."""
    depth = 0
    for j in range(i, len(text)):
        if text[j] == "(":
            depth += 1
        elif text[j] == ")":
            depth -= 1
            if depth == 0:
                return j
    return -1


def split_params(plist):
    """The parameters of a parameter list (top-level commas only)."""
    parts, depth, cur = [], 0, []
    for ch in plist:
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        if ch == "," and depth == 0:
            parts.append("".join(cur).strip())
            cur = []
        else:
            cur.append(ch)
    last = "".join(cur).strip()
    if last or parts:
        parts.append(last)
    if parts == ["void"] or parts == [""]:
        return []
    return parts


def param_name(p):
    """The name of one parameter declaration ('' when it has none)."""
    fp = re.search(r"\(\s*\*\s*(\w*)\s*\)", p)  # function pointer: PetscErrorCode (*fn)(...)
    if fp:
        return fp.group(1)
    p = re.sub(r"\[[^\]]*\]", " ", p)
    ids = [t for t in re.findall(r"[A-Za-z_]\w*", p) if t not in QUALIFIERS]
    return ids[-1] if len(ids) >= 2 else ""


def norm_param(p):
    """A parameter declaration with its whitespace normalised, to compare the header's with the definition's."""
    p = re.sub(r"\s+", " ", p.strip())
    return re.sub(r"\s*([*&\[\](),])\s*", r"\1", p)


def line_of(text, pos):
    return text.count("\n", 0, pos) + 1


def public_functions(headers):
    """[(name, [param names], header, line)] of the PETSC_EXTERN function declarations."""
    found = []
    for h in headers:
        with open(h, encoding="utf-8") as f:
            text = f.read()
        code = strip_comments(text)
        for m in re.finditer(r"\bPETSC_EXTERN\b", code):
            # the statement: up to ';' or '{' outside parentheses
            depth, j = 0, m.end()
            while j < len(code):
                ch = code[j]
                if ch == "(":
                    depth += 1
                elif ch == ")":
                    depth -= 1
                elif ch in ";{" and depth == 0:
                    break
                j += 1
            stmt = code[m.end():j]
            k = stmt.find("(")
            if k < 0:
                continue  # a variable (PetscClassId, PetscFunctionList, ...)
            head = stmt[:k].rstrip()
            nm = re.search(r"([A-Za-z_]\w*)$", head)
            if not nm or nm.group(1) in QUALIFIERS:
                continue
            if re.match(r"\s*\*", stmt[k + 1:]):
                continue  # a function pointer variable
            close = matching_paren(stmt, k)
            if close < 0:
                continue
            params = split_params(stmt[k + 1:close])
            found.append((nm.group(1), [param_name(p) for p in params], h, line_of(code, m.end() + k), [norm_param(p) for p in params]))
    return found


def source_files(src):
    files = []
    for root, dirs, names in os.walk(src):
        dirs.sort()
        for nm in sorted(names):
            if nm.endswith((".cxx", ".cpp", ".cc", ".c", ".h", ".hpp")):
                files.append(os.path.join(root, nm))
    return files


class Source:
    def __init__(self, path):
        self.path = path
        with open(path, encoding="utf-8") as f:
            self.text = f.read()
        self.spans = []
        self.code = strip_comments(self.text, self.spans)
        self.lines = self.text.split("\n")
        self.offsets = [0]
        for l in self.lines:
            self.offsets.append(self.offsets[-1] + len(l) + 1)
        self.codelines = self.code.split("\n")

    def definitions(self, name):
        """[(start line (1-based), [param names], [normalised parameters])] of the definitions of name."""
        defs = []
        if name not in self.code:
            return defs
        for m in re.finditer(r"\b%s\s*\(" % re.escape(name), self.code):
            before = self.code[:m.start()].rstrip()
            if before.endswith(("::", ".", "->")):
                continue
            k = m.end() - 1
            close = matching_paren(self.code, k)
            if close < 0:
                continue
            rest = self.code[close + 1:].lstrip()
            if not rest.startswith("{"):
                continue  # a call or a declaration
            # a call inside an expression, e.g. "if (f(x)) {": the name must start the declarator
            linestart = self.code.rfind("\n", 0, m.start()) + 1
            prefix = self.code[linestart:m.start()]
            if re.search(r"[=(,!&|?:]|\breturn\b|\bif\b|\bwhile\b", prefix):
                continue
            line = line_of(self.code, m.start())
            if not prefix.strip():  # the return type on the line(s) above
                l = line - 1
                while l >= 1 and not self.codelines[l - 1].strip():
                    l -= 1
                if l >= 1 and re.search(r"\w\s*\**\s*$", self.codelines[l - 1]) and not self.codelines[l - 1].rstrip().endswith((";", "}", "{")):
                    line = l
            plist = split_params(self.code[k + 1:close])
            defs.append((line, [param_name(p) for p in plist], [norm_param(p) for p in plist]))
        return defs

    def block_above(self, line):
        """(kind, text) of the comment directly above line (blank lines between allowed): kind '/**', '/*@', '/*'
        or None."""
        start = self.offsets[line - 1]
        prev = [sp for sp in self.spans if sp[1] <= start]
        if not prev:
            return None, ""
        a, b = prev[-1]
        if self.text[b:start].strip():
            return None, ""  # code between the comment and the definition
        text = self.text[a:b]
        if (text.startswith("/**") and not text.startswith("/**/")) or text.startswith("/*!"):
            return "/**", text
        if text.startswith("/*@"):
            return "/*@", text
        return "/*", text


def block_body(text):
    """The block's text without the comment markers and leading '*'."""
    body = text[3:-2] if text.endswith("*/") else text[3:]
    return "\n".join(re.sub(r"^\s*\*?\s?", "", l) for l in body.split("\n"))


def check_block(name, names, body):
    """What a function's doc block lacks: [problem, ...]."""
    problems = []
    if not re.search(r"[@\\]brief\b", body):
        problems.append("no @brief")
    elif not re.search(r"[@\\]brief\s+%s\s+-\s+\S" % re.escape(name), body):
        problems.append("@brief does not start with '%s - '" % name)
    documented = {}
    for m in re.finditer(r"[@\\]param(\[[^\]]*\])?\s+(\w+)", body):
        documented[m.group(2)] = m.group(1)
    for nm in names:
        if not nm:
            continue
        if nm not in documented:
            problems.append("no @param for '%s'" % nm)
        elif not documented[nm] or documented[nm].replace(" ", "") not in ("[in]", "[out]", "[in,out]"):
            problems.append("@param %s without [in], [out] or [in,out]" % nm)
    for nm in documented:
        if nm not in names:
            problems.append("@param '%s' is not a parameter of %s" % (nm, name))
    if not re.search(r"[@\\]par\s+(not\s+collective|logically\s+collective|collective)\b", body, re.I):
        problems.append("no '@par Collective', '@par Logically collective' or '@par Not collective'")
    if not re.search(r"[@\\]par\s+Options\s+Database\s+Keys?\b", body, re.I):
        problems.append("no '@par Options Database Keys' (write none where there are none)")
    lv = re.search(r"[@\\]par\s+Level\b\s*(\w*)", body)
    if not lv:
        problems.append("no '@par Level'")
    elif lv.group(1).lower() not in LEVELS:
        problems.append("'@par Level' is not followed by one of %s" % ", ".join(LEVELS))
    if not re.search(r"[@\\](see|sa)\b", body):
        problems.append("no @see")
    return problems


def check(include, src, types, root=None):
    """(number of public functions, [offender lines])."""
    rel = (lambda p: os.path.relpath(p, root)) if root else (lambda p: p)
    headers = sorted(os.path.join(include, f) for f in os.listdir(include) if f.endswith(".h"))
    funcs = public_functions(headers)
    sources = [Source(p) for p in source_files(src)]
    offenders = []
    seen = set()
    for name, hnames, header, hline, hparams in funcs:
        if name in seen:
            continue
        seen.add(name)
        defs = [(s, l, p, q) for s in sources for (l, p, q) in s.definitions(name)]
        if not defs:
            offenders.append("%s:%d: %s: declared PETSC_EXTERN but no definition found under %s" % (rel(header), hline, name, rel(src)))
            continue
        for s, line, dnames, dparams in defs:
            where = "%s:%d: %s" % (rel(s.path), line, name)
            problems = []
            for k, hn in enumerate(hnames):
                dn = dnames[k] if k < len(dnames) else ""
                if not hn:
                    problems.append("parameter %d has no name in %s:%d (name it%s)" % (k + 1, rel(header), hline, " '%s', as the definition does" % dn if dn else ""))
                elif dn and dn != hn:
                    problems.append("parameter %d is '%s' in %s:%d but '%s' in the definition (Doxygen matches by name)" % (k + 1, hn, rel(header), hline, dn))
                elif k < len(dparams) and hparams[k] != dparams[k]:
                    problems.append("parameter %d is written '%s' in %s:%d but '%s' in the definition (write it alike, "
                                    "inner names of function pointers included: Doxygen then does not match the "
                                    "declaration with the documented definition)" % (k + 1, hparams[k], rel(header), hline, dparams[k]))
            if len(dnames) != len(hnames):
                problems.append("%d parameters in %s:%d, %d in the definition" % (len(hnames), rel(header), hline, len(dnames)))
            names = [hn or (dnames[k] if k < len(dnames) else "") for k, hn in enumerate(hnames)]
            kind, text = s.block_above(line)
            if kind is None:
                problems.append("no /** ... */ doc block directly above the definition")
            elif kind == "/*@":
                problems.append("a PETSc-style /*@ comment above the definition, not a Doxygen /** ... */ block")
            elif kind == "/*":
                problems.append("a plain /* comment above the definition, not a Doxygen /** ... */ block")
            else:
                problems += check_block(name, names, block_body(text))
            for pr in problems:
                offenders.append("%s: %s" % (where, pr))
    if types:
        macros = set()
        for h in headers:
            with open(h, encoding="utf-8") as f:
                macros |= set(re.findall(r"^\s*#\s*define\s+(\w+)", f.read(), re.M))
        base = os.path.dirname(os.path.abspath(src))
        for tdir in TYPE_DIRS:
            d = os.path.join(base, tdir)
            if not os.path.isdir(d):
                continue
            for impl in sorted(os.listdir(d)):
                idir = os.path.join(d, impl)
                if not os.path.isdir(idir):
                    continue
                ok, why = False, "no /** ... */ block with @def <TYPE MACRO> and '@par Level'"
                for p in source_files(idir):
                    with open(p, encoding="utf-8") as f:
                        text = f.read()
                    for m in re.finditer(r"/\*\*(?!/).*?\*/", text, re.S):
                        body = block_body(m.group(0))
                        dm = re.search(r"[@\\]def\s+(\w+)", body)
                        if not dm:
                            continue
                        if dm.group(1) not in macros:
                            why = "@def %s is not a macro of the public headers" % dm.group(1)
                            continue
                        lv = re.search(r"[@\\]par\s+Level\b\s*(\w*)", body)
                        if not lv or lv.group(1).lower() not in LEVELS:
                            why = "the @def %s block has no '@par Level' with one of %s" % (dm.group(1), ", ".join(LEVELS))
                            continue
                        ok = True
                if not ok:
                    offenders.append("%s: type '%s': %s" % (rel(idir), impl, why))
    return len(seen), offenders


def selftest(here):
    """The checker must fail on the fixture, with exactly the expected problems."""
    fix = os.path.join(here, "docblocks_fixture")
    n, offenders = check(os.path.join(fix, "include"), os.path.join(fix, "src"), False, fix)
    expected = [
        ("FixGood", None),
        ("FixNoBlock", "no /** ... */ doc block"),
        ("FixPetscComment", "PETSc-style /*@ comment"),
        ("FixMissingParam", "no @param for 'n'"),
        ("FixMissingParam", "no '@par Level'"),
        ("FixMissingParam", "no @see"),
        ("FixWrongName", "@param 'xs' is not a parameter"),
        ("FixWrongName", "no @param for 'x'"),
        ("FixWrongName", "no '@par Collective'"),
        ("FixUnnamed", "parameter 2 has no name"),
        ("FixHookText", "parameter 2 is written"),
        ("FixNoDefinition", "no definition found"),
    ]
    fails = 0
    for fn, what in expected:
        hits = [o for o in offenders if (": %s:" % fn) in o or (" %s: " % fn) in o]
        if what is None:
            if hits:
                print("selftest FAIL: the documented %s was reported: %s" % (fn, hits))
                fails += 1
        elif not any(what in o for o in hits):
            print("selftest FAIL: %s: expected a report containing %r, got %s" % (fn, what, hits))
            fails += 1
    if n != 8:
        print("selftest FAIL: %d public functions in the fixture, expected 8" % n)
        fails += 1
    if not offenders:
        print("selftest FAIL: the checker passed the fixture, which lacks doc blocks")
        fails += 1
    print("check_docblocks selftest: the fixture gave %d reports:" % len(offenders))
    for o in offenders:
        print("  " + o)
    print("check_docblocks selftest: %s" % ("PASS" if not fails else "FAIL"))
    return 0 if not fails else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root", help="source tree: --include ROOT/include --src ROOT/src")
    ap.add_argument("--include", help="folder of the installed headers (every *.h is public)")
    ap.add_argument("--src", help="folder of the definitions")
    ap.add_argument("--types", action="store_true", help="also require a doc block per scene, physics, TS and TSAdapt type")
    ap.add_argument("--stamp", help="file written when the check passes")
    ap.add_argument("--selftest", action="store_true", help="check the checker on tests/docblocks_fixture")
    ap.add_argument("-q", "--quiet", action="store_true")
    a = ap.parse_args()
    here = os.path.dirname(os.path.abspath(__file__))
    if a.selftest:
        return selftest(here)
    root = a.root
    include = a.include or (os.path.join(root, "include") if root else None)
    src = a.src or (os.path.join(root, "src") if root else None)
    if not include or not src or not os.path.isdir(include) or not os.path.isdir(src):
        ap.print_usage(sys.stderr)
        print("check_docblocks: give --root, or --include and --src (existing folders)", file=sys.stderr)
        return 2
    n, offenders = check(include, src, a.types, root)
    if offenders:
        for o in offenders:
            print(o)
        print("check_docblocks: %d problem(s) in the doc blocks of the %d public functions%s: every PETSC_EXTERN function "
              "of %s needs a /** ... */ block above its definition with @brief NAME - ..., @param[in|out] for each "
              "parameter, @par Collective|Logically collective|Not collective, @par Options Database Keys, @par Level "
              "and @see (see tests/check_docblocks.py)" % (len(offenders), n, " and types" if a.types else "", include))
        return 1
    if not a.quiet:
        print("check_docblocks: the %d public functions%s have doc blocks" % (n, " and every scene, physics and TS type" if a.types else ""))
    if a.stamp:
        with open(a.stamp, "w") as f:
            f.write("%d public functions documented\n" % n)
    return 0


if __name__ == "__main__":
    sys.exit(main())
