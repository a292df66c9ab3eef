#!/usr/bin/python3
"""The docs cannot rot: every `$ rrrt ...` command of a ```console block in
README.md and docs/*.md runs (from the checkout root, page by page in order)
and must exit as shown (0, or N for a line ending in `# exits N`) and print
the first output line shown (digits masked); and every relative link of
those pages resolves (a file, or a file under out/ an example writes, and a
heading for #anchors into Markdown).
docs/notes/ is history and not checked.
usage: docs_test.py examples|links RRRT_EXE"""
import os
import re
import shlex
import shutil
import subprocess
import sys
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SHARED = os.path.join(os.path.dirname(ROOT), "shared")
MODE, RRRT = sys.argv[1], os.path.abspath(sys.argv[2])
IN_CI = os.environ.get("CI") == "true"


def pages():
    found = [os.path.join(ROOT, "README.md")]
    docs = os.path.join(ROOT, "docs")
    for name in sorted(os.listdir(docs)) if os.path.isdir(docs) else []:
        if name.endswith(".md"):
            found.append(os.path.join(docs, name))
    return found


def console_examples(text):
    """(line number, command, expected exit, first output line or None) per `$ rrrt` line."""
    examples, block, lines = [], None, text.split("\n")
    for number, line in enumerate(lines, 1):
        if line.startswith("```"):
            block = line[3:].strip() if block is None else None
            continue
        if block == "console" and line.startswith("$ rrrt "):
            command, _, tail = line[2:].partition("  # exits ")
            following = lines[number] if number < len(lines) else "```"
            first = None if following.startswith(("$ ", "```", "...")) else following
            examples.append((number, command.strip(), int(tail) if tail else 0, first))
    return examples


def mask(line):
    return re.sub(r"\d+", "N", line.strip())


def slug(heading):
    text = re.sub(r"[`*_\[\]()]", "", heading.strip().lower())
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path):
    with open(path) as f:
        return {slug(m.group(1)) for m in re.finditer(r"(?m)^#+ (.+)$", f.read())}


class Examples(unittest.TestCase):
    def test_every_command_runs_as_shown(self):
        scratch = os.path.join(ROOT, "out", "docs")  # where the examples write: emptied, so they run again
        shutil.rmtree(scratch, ignore_errors=True)
        os.makedirs(scratch)
        ran = 0
        for page in pages():
            with open(page) as f:
                examples = console_examples(f.read())
            for number, command, status, first in examples:
                where = f"{os.path.relpath(page, ROOT)}:{number}: {command}"
                if "../shared" in command and not os.path.isdir(SHARED):
                    if IN_CI:
                        self.fail(f"{where}: ../shared is missing (CI=true)")
                    print(f"skipped (no ../shared): {where}")
                    continue
                argv = shlex.split(command)
                proc = subprocess.run([RRRT] + argv[1:], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                      text=True, timeout=120, stdin=subprocess.DEVNULL)
                self.assertEqual(proc.returncode, status, f"{where}\n{proc.stdout}{proc.stderr}")
                output = (proc.stdout + proc.stderr).split("\n")
                if first is not None:
                    self.assertEqual(mask(output[0]), mask(first), f"{where}: first line of output")
                ran += 1
        print(f"ran {ran} documented commands")
        self.assertGreater(ran, 0)


def example_outputs():
    """The files under out/ that the pages' examples name (they write them when they run)."""
    named = set()
    for page in pages():
        with open(page) as f:
            for _, command, _, _ in console_examples(f.read()):
                named.update(os.path.normpath(os.path.join(ROOT, t)) for t in shlex.split(command)
                             if t.startswith("out/"))
    return named


class Links(unittest.TestCase):
    def test_every_relative_link_resolves(self):
        checked, broken = 0, []
        written = example_outputs()  # a link to a file an example writes resolves once the examples ran
        for page in pages():
            with open(page) as f:
                text = re.sub(r"(?s)```.*?```", "", f.read())
            for target in re.findall(r"\]\(([^)\s]+)\)", text):
                if re.match(r"[a-z]+:", target):
                    continue
                path, _, anchor = target.partition("#")
                resolved = os.path.normpath(os.path.join(os.path.dirname(page), path)) if path else page
                where = f"{os.path.relpath(page, ROOT)}: ({target})"
                if not os.path.exists(resolved) and resolved not in written:
                    broken.append(f"{where}: no such file")
                elif anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
                    broken.append(f"{where}: no such heading")
                checked += 1
        print(f"checked {checked} links")
        self.assertGreater(checked, 0)
        self.assertEqual(broken, [], "\n".join(broken))


if __name__ == "__main__":
    suite = {"examples": Examples, "links": Links}[MODE]
    result = unittest.TextTestRunner(verbosity=2).run(unittest.defaultTestLoader.loadTestsFromTestCase(suite))
    sys.exit(0 if result.wasSuccessful() else 1)
