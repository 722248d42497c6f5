#!/usr/bin/env python3
"""Checks that keep the documentation true to the repository (ctest runs each).

  check_docs.py links              every relative link and image in README.md, CHANGELOG.md and
                                   docs/ resolves, anchors included
  check_docs.py markers            every sh block of README.md, getting-started and tutorials
                                   says whether a test runs it
  check_docs.py words              no tracked file cites documents the repository does not hold
  check_docs.py embedded           every block after '<!-- file: PATH -->' is PATH, as committed
  check_docs.py blocks BUILD [MD…] runs the runnable sh blocks of each page, in order, in a
                                   scratch copy of the repository that uses the build folder BUILD
  check_docs.py readme-table FILE  README's main table equals FILE (what the main job printed)

Standard library only. Exit 0 when the check passes, 1 when it finds something, 2 on bad usage.
"""

import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import unicodedata

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RUNNABLE = "<!-- runnable -->"
NOT_RUNNABLE = re.compile(r"<!-- not-runnable: .+ -->")
# The pages whose sh blocks a reader copies: each block says whether the blocks test runs it.
BLOCK_PAGES = ["README.md", "docs/getting-started", "docs/tutorials", "docs/concepts"]


def markdown_files(paths):
    out = []
    for p in paths:
        full = os.path.join(ROOT, p)
        if os.path.isdir(full):
            for d, _, files in os.walk(full):
                out += [os.path.relpath(os.path.join(d, f), ROOT) for f in files if f.endswith(".md")]
        elif os.path.exists(full):
            out.append(p)
    return sorted(out)


def read(rel):
    with open(os.path.join(ROOT, rel), encoding="utf-8") as f:
        return f.read()


def fenced_blocks(text):
    """(line of the opening fence, language, body, the line before the fence) per block."""
    lines = text.split("\n")
    blocks, i = [], 0
    while i < len(lines):
        m = re.match(r"^(\s*)(```+|~~~+)\s*([\w+-]*)", lines[i])
        if m:
            fence, lang, start = m.group(2), m.group(3), i
            body = []
            i += 1
            while i < len(lines) and not lines[i].strip().startswith(fence):
                body.append(lines[i])
                i += 1
            before = lines[start - 1].strip() if start > 0 else ""
            blocks.append((start + 1, lang, "\n".join(body), before))
        i += 1
    return blocks


def strip_code(text):
    """The text with fenced blocks and inline code removed, so links inside code are not links."""
    out, in_fence, fence = [], False, ""
    for line in text.split("\n"):
        m = re.match(r"^\s*(```+|~~~+)", line)
        if m and (not in_fence or line.strip().startswith(fence)):
            in_fence, fence = (not in_fence), m.group(1)
            out.append("")
            continue
        out.append("" if in_fence else re.sub(r"`[^`]*`", "", line))
    return "\n".join(out)


def slug(heading):
    """The anchor Python-Markdown's toc extension gives a heading."""
    text = re.sub(r"`|\*|_(?=\w)|(?<=\w)_|\[|\]\([^)]*\)", "", heading)
    text = unicodedata.normalize("NFKD", text)
    text = re.sub(r"[^\w\s-]", "", text).strip().lower()
    return re.sub(r"[-\s]+", "-", text)


def anchors(rel):
    names, seen = set(), {}
    for line in strip_code(read(rel)).split("\n"):
        m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if m:
            s = slug(m.group(1))
            n = seen.get(s, 0)
            seen[s] = n + 1
            names.add(s if n == 0 else f"{s}_{n}")
    return names


def report(bad, summary):
    """Prints each finding, then the check's summary line; the exit code the findings give."""
    for b in bad:
        print(b)
    print(summary)
    return 1 if bad else 0


def check_links():
    bad = []
    files = markdown_files(["README.md", "CHANGELOG.md", "docs"])
    for rel in files:
        text = strip_code(read(rel))
        targets = re.findall(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)", text)
        targets += re.findall(r"<img [^>]*src=\"([^\"]+)\"", text)
        for t in targets:
            if re.match(r"^[a-z]+:", t):
                continue  # an absolute URL: not checked here (no network)
            path, _, anchor = t.partition("#")
            dest = os.path.normpath(os.path.join(os.path.dirname(rel), path)) if path else rel
            if not os.path.exists(os.path.join(ROOT, dest)):
                bad.append(f"{rel}: link to {t}: {dest} does not exist")
            elif anchor and dest.endswith(".md") and anchor not in anchors(dest):
                bad.append(f"{rel}: link to {t}: {dest} has no heading with the anchor #{anchor}")
    return report(bad, f"links: {len(files)} pages, {len(bad)} broken link(s)")


def check_markers():
    bad, n = [], 0
    for rel in markdown_files(BLOCK_PAGES):
        for line, lang, _, before in fenced_blocks(read(rel)):
            if lang not in ("sh", "bash", "shell"):
                continue
            n += 1
            if before != RUNNABLE and not NOT_RUNNABLE.fullmatch(before):
                bad.append(f"{rel}:{line}: a sh block needs '{RUNNABLE}' or "
                           "'<!-- not-runnable: REASON -->' on the line before it")
    return report(bad, f"markers: {n} sh blocks, {len(bad)} unmarked")


def check_embedded():
    bad, n = [], 0
    for rel in markdown_files(["README.md", "docs"]):
        for line, _, body, before in fenced_blocks(read(rel)):
            m = re.fullmatch(r"<!-- file: (\S+) -->", before)
            if not m:
                continue
            n += 1
            path = m.group(1)
            if not os.path.isfile(os.path.join(ROOT, path)):
                bad.append(f"{rel}:{line}: {path} does not exist")
            elif read(path).rstrip("\n") != body.rstrip("\n"):
                bad.append(f"{rel}:{line}: the block differs from {path}; paste the file again")
    return report(bad, f"embedded: {n} blocks that quote a file, {len(bad)} differ")


def tracked_files():
    out = subprocess.run(["git", "-C", ROOT, "ls-files", "-co", "--exclude-standard"],
                         capture_output=True, text=True, check=True).stdout
    return [f for f in out.split("\n") if f and os.path.isfile(os.path.join(ROOT, f))]


def check_words():
    # Documents a reader of this repository does not have, and where a text speaks of one machine.
    # Spelled in pieces, so that a search of the repository for them does not find this line.
    pattern = re.compile("|".join(["S" + "PEC", "S" + r"TYLE\.md", "[Ii]" + "ssue [0-9]",
                                   "this " + "machine"]))
    bad = []
    for rel in tracked_files():
        if rel.endswith((".png", ".jpg", ".mp4", ".xml.gz")):
            continue
        try:
            text = read(rel)
        except UnicodeDecodeError:
            continue
        for i, line in enumerate(text.split("\n"), 1):
            if pattern.search(line):
                bad.append(f"{rel}:{i}: {line.strip()[:120]}")
    return report(bad, f"words: {len(bad)} line(s) cite what the repository does not hold")


def scratch_copy(build):
    """A temporary repository root: the shipped files copied, build/ the real build folder."""
    d = tempfile.mkdtemp(prefix="forcebench-docs-")
    for name in ("scenarios", "models", "examples", "scripts", "docs"):
        shutil.copytree(os.path.join(ROOT, name), os.path.join(d, name), symlinks=True)
    for name in ("README.md", "CMakeLists.txt"):
        shutil.copy(os.path.join(ROOT, name), d)
    os.symlink(os.path.abspath(build), os.path.join(d, "build"))
    return d


def run_blocks(build, pages):
    if not os.path.exists(os.path.join(build, "forcebench")):
        print(f"blocks: {build}/forcebench is not built", file=sys.stderr)
        return 2
    failed = 0
    for rel in markdown_files(pages or BLOCK_PAGES):
        script = ["set -euo pipefail"]
        count = 0
        for line, lang, body, before in fenced_blocks(read(rel)):
            if lang in ("sh", "bash", "shell") and before == RUNNABLE:
                count += 1
                script += [f"echo 'blocks: {rel}:{line}' >&2", body]
        if not count:
            continue
        d = scratch_copy(build)
        t0 = time.monotonic()
        p = subprocess.run(["bash", "-c", "\n".join(script)], cwd=d, capture_output=True,
                           text=True, stdin=subprocess.DEVNULL, timeout=1200)
        dt = time.monotonic() - t0
        if p.returncode != 0:
            failed += 1
            where = [l for l in p.stderr.split("\n") if l.startswith("blocks: ")]
            print(f"blocks: {rel}: FAILED with exit {p.returncode} in the block at "
                  f"{where[-1][8:] if where else '?'}")
            print("  stdout (last lines):\n    " + "\n    ".join(p.stdout.split("\n")[-15:]))
            print("  stderr (last lines):\n    " + "\n    ".join(p.stderr.split("\n")[-15:]))
        else:
            print(f"blocks: {rel}: {count} block(s) passed in {dt:.1f} s")
        shutil.rmtree(d, ignore_errors=True)
    return 1 if failed else 0


def readme_table(summary):
    blocks = fenced_blocks(read("README.md"))
    table = [b for b in blocks if b[3].startswith("<!-- main-table")]
    if len(table) != 1:
        print("readme-table: README.md needs exactly one block after '<!-- main-table … -->'")
        return 1
    with open(summary, encoding="utf-8") as f:
        want = f.read().rstrip("\n")
    if table[0][2].rstrip("\n") != want:
        print(f"readme-table: README.md:{table[0][0]}: the main table differs from {summary}; "
              "paste the first table bash scripts/main.sh prints")
        return 1
    print("readme-table: README.md's main table is the main job's")
    return 0


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    cmd, args = argv[1], argv[2:]
    if cmd == "links" and not args:
        return check_links()
    if cmd == "markers" and not args:
        return check_markers()
    if cmd == "words" and not args:
        return check_words()
    if cmd == "embedded" and not args:
        return check_embedded()
    if cmd == "blocks" and args:
        return run_blocks(args[0], args[1:])
    if cmd == "readme-table" and len(args) == 1:
        return readme_table(args[0])
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
