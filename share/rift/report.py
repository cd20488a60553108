#!/usr/bin/env python3
"""One self-contained HTML report of a run: its summary, every check with PASS/FAIL, the pictures (embedded, so the
page is one file that can be mailed or archived), the options used, Rift's version, the machine, the wall time and
the particle-steps per second.

  report.py --summary tunnel_summary.md --log run.log --images DIR/*.png DIR/*.gif --options "..." -o report.html
  report.py --check report.html        (parse a report: every embedded image decodes, checks are listed; exit 1 if not)

The summary is the run's Markdown summary (the tunnel's tunnel_summary.md); the checks are its lines (and the log's)
that end in ': PASS' or ': FAIL'.  Needs only the Python standard library.
"""
import argparse
import base64
import datetime
import glob
import html
import html.parser
import os
import platform
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def atomic_write(path, text):
    """write to a temporary name and rename: an interrupted run or study never leaves a half-written file"""
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def machine():
    cpu = ""
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    osname = ""
    try:
        for line in open("/etc/os-release"):
            if line.startswith("PRETTY_NAME="):
                osname = line.split("=", 1)[1].strip().strip('"')
    except OSError:
        pass
    return "%s, %d cores, %s (%s)" % (cpu or platform.processor() or "unknown CPU", os.cpu_count() or 0, osname or platform.platform(), platform.node())


def version():
    try:
        v = subprocess.run(["git", "-C", HERE, "describe", "--always", "--dirty"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True).stdout.strip()
    except OSError:
        v = ""
    return v or "unknown (not a git checkout)"


def markdown(md):
    """the little Markdown the summaries use: headings, ``` blocks, tables, paragraphs"""
    out, code, table = [], False, []

    def flush():
        if table:
            rows = [[c.strip() for c in r.strip().strip("|").split("|")] for r in table if not re.match(r"^\s*\|?\s*-+", r)]
            out.append("<table>" + "".join("<tr>" + "".join(("<th>%s</th>" if i == 0 else "<td>%s</td>") % html.escape(c) for c in r) + "</tr>" for i, r in enumerate(rows)) + "</table>")
            table.clear()

    for line in md.splitlines():
        if line.startswith("```"):
            flush()
            out.append("</pre>" if code else "<pre>")
            code = not code
        elif code:
            out.append(html.escape(line))
        elif line.startswith("|"):
            table.append(line)
        else:
            flush()
            m = re.match(r"^(#+)\s+(.*)", line)
            if m:
                n = min(len(m.group(1)) + 1, 4)
                out.append("<h%d>%s</h%d>" % (n, html.escape(m.group(2)), n))
            elif line.strip():
                out.append("<p>%s</p>" % html.escape(line))
    flush()
    return "\n".join(out)


def checks(texts):
    seen, rows = set(), []
    for t in texts:
        for line in t.splitlines():
            m = re.match(r"^(?:check: )?(.*): (PASS|FAIL)\s*$", line.strip())
            if m and line.strip() not in seen:
                seen.add(line.strip()), rows.append((m.group(1), m.group(2)))
    return rows


def write_study(summary, runs, images, title, output, extra=()):
    """the report of a study: its Markdown summary, the check lines of every run's log or summary prefixed by the
    run's label (runs: [(label, path)]; a path that does not exist is skipped) after the extra lines, and the
    pictures; the checks are kept beside the page as <output>_checks.txt"""
    lines = list(extra)
    for label, path in runs:
        if os.path.isfile(path):
            lines += ["%s: %s" % (label, ln.strip()) for ln in open(path, errors="replace") if re.search(r": (PASS|FAIL)\s*$", ln)]
    log = os.path.splitext(output)[0] + "_checks.txt"
    atomic_write(log, "\n".join(lines) + "\n")
    write(argparse.Namespace(summary=summary, log=log, images=images, options=" ".join(sys.argv[1:]), title=title, output=output))


def image(path):
    ext = os.path.splitext(path)[1].lower().lstrip(".")
    mime = {"png": "image/png", "gif": "image/gif", "jpg": "image/jpeg", "jpeg": "image/jpeg", "svg": "image/svg+xml"}.get(ext)
    if not mime:
        sys.exit("report.py: %s: not an image this report embeds (png, gif, jpg, svg)" % path)
    data = base64.b64encode(open(path, "rb").read()).decode()
    return '<figure><img alt="%s" src="data:%s;base64,%s"><figcaption>%s</figcaption></figure>' % (html.escape(os.path.basename(path)), mime, data, html.escape(os.path.basename(path)))


def write(a):
    summary = open(a.summary).read() if a.summary else ""
    log = open(a.log, errors="replace").read() if a.log else ""
    rows = checks([summary, log])
    nfail = sum(1 for _, r in rows if r == "FAIL")
    wall = re.search(r"(\d+) steps in (\S+) s wall time on (\d+) ranks?", summary + log)
    parts = re.search(r"(\d+) particles", summary + log)
    perf = ""
    if wall and parts:
        steps, w, ranks, n = int(wall.group(1)), float(wall.group(2)), int(wall.group(3)), int(parts.group(1))
        perf = "%d particles, %d steps in %.1f s of wall time on %d rank%s: %.3g particle-steps/s, %.3g per core" % (n, steps, w, ranks, "s" if ranks > 1 else "", n * steps / w, n * steps / w / ranks)
    images = []
    for pat in a.images:
        images += sorted(glob.glob(pat)) if any(ch in pat for ch in "*?[") else [pat]
    for p in images:
        if not os.path.isfile(p):
            sys.exit("report.py: no image %s" % p)
    status = "all %d checks PASS" % len(rows) if rows and not nfail else ("%d of %d checks FAIL" % (nfail, len(rows)) if rows else "no checks found")
    page = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>%(title)s</title>
<style>body{font-family:sans-serif;max-width:70em;margin:2em auto;padding:0 1em;color:#222}
pre{background:#f4f4f4;padding:.6em;overflow-x:auto} table{border-collapse:collapse;margin:.5em 0}
td,th{border:1px solid #ccc;padding:.2em .5em;text-align:left} .PASS{color:#070;font-weight:bold} .FAIL{color:#b00;font-weight:bold}
figure{display:inline-block;margin:.5em;vertical-align:top} img{max-width:100%%;border:1px solid #ddd} .status{font-size:1.2em}</style></head>
<body><h1>%(title)s</h1>
<p class="status">%(status)s</p>
<table><tr><th>written</th><td>%(date)s</td></tr><tr><th>Rift version</th><td>%(version)s</td></tr>
<tr><th>machine</th><td>%(machine)s</td></tr><tr><th>cost</th><td>%(perf)s</td></tr>
<tr><th>options</th><td><code>%(options)s</code></td></tr></table>
<h2>Checks</h2>
<table><tr><th>check</th><th>result</th></tr>%(checks)s</table>
<h2>Summary</h2>
%(summary)s
<h2>Pictures</h2>
%(images)s
</body></html>
""" % {"title": html.escape(a.title), "status": html.escape(status), "date": datetime.datetime.now().strftime("%Y-%m-%d %H:%M"),
       "version": html.escape(version()), "machine": html.escape(machine()), "perf": html.escape(perf or "not found in the summary or log"),
       "options": html.escape(a.options or "(not given)"),
       "checks": "".join('<tr><td>%s</td><td class="%s">%s</td></tr>' % (html.escape(c), r, r) for c, r in rows),
       "summary": markdown(summary) if summary else "<p>(no summary)</p>", "images": "\n".join(image(p) for p in images)}
    atomic_write(a.output, page)
    print("report.py: %s: %s, %d pictures" % (a.output, status, len(images)))


class Parse(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.images, self.results = [], []
        self._td = None

    def handle_starttag(self, tag, attrs):
        d = dict(attrs)
        if tag == "img":
            self.images.append(d.get("src", ""))
        if tag == "td" and d.get("class") in ("PASS", "FAIL"):
            self.results.append(d["class"])


def check(path):
    p = Parse()
    p.feed(open(path).read())
    bad = []
    for src in p.images:
        m = re.match(r"data:image/(png|gif|jpeg|svg\+xml);base64,(.*)$", src, re.S)
        if not m:
            bad.append("an image that is not embedded: %s" % src[:60])
            continue
        raw = base64.b64decode(m.group(2))
        magic = {"png": b"\x89PNG", "gif": b"GIF8", "jpeg": b"\xff\xd8"}.get(m.group(1))
        if magic and not raw.startswith(magic) or len(raw) < 100:
            bad.append("an embedded %s image that does not decode" % m.group(1))
    print("report.py --check: %d embedded images, %d checks (%d PASS, %d FAIL)%s" % (len(p.images), len(p.results), p.results.count("PASS"), p.results.count("FAIL"), "; " + "; ".join(bad) if bad else ""))
    return 0 if p.images and not bad else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--summary", help="the run's Markdown summary")
    ap.add_argument("--log", help="the run's log (its check lines are listed too)")
    ap.add_argument("--images", nargs="*", default=[], help="pictures to embed (globs allowed)")
    ap.add_argument("--options", default="", help="the options the run was given")
    ap.add_argument("--title", default="Rift run report")
    ap.add_argument("-o", "--output", default="report.html")
    ap.add_argument("--check", metavar="REPORT", help="parse a report and check it (exit 1 if an image does not decode or nothing is listed)")
    a = ap.parse_args()
    if a.check:
        sys.exit(check(a.check))
    if not a.summary and not a.log:
        ap.error("give --summary and/or --log")
    write(a)


if __name__ == "__main__":
    main()
