#!/usr/bin/python3
"""doc/atlas.md: a row for every DEM figure of the thesis' chapters 3 (3.9-3.43) and 4
(4.1-4.14), and every command of the atlas accepted by the tool it names: a study command
with --show (the sample and its program, nothing run), a campaign command by `campaign
check` with the same campaign and size options, any other command by its --help (the
command and its subcommand exist)."""

import os
import re
import shlex
import subprocess
import sys
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ATLAS = os.path.join(ROOT, "doc", "atlas.md")
FIGURES = [f"3.{k}" for k in range(9, 44)] + [f"4.{k}" for k in range(1, 15)]
# options of `campaign run` that `campaign check` does not take (where and how it runs)
RUN_ONLY = {"--out": 1, "--cores": 1, "--slurm": 0, "--jobs": 1, "--dry-run": 0}


def rows():
    """{figure: (command cell, whole row)} of the atlas' tables."""
    out = {}
    with open(ATLAS) as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) >= 5 and re.fullmatch(r"\d\.\d+", cells[0]):
                out[cells[0]] = (cells[1], line)
    return out


def commands(cell):
    return [c for c in re.findall(r"`([^`]+)`", cell) if c.startswith("wetgran ")]


def wetgran(args):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.path.join(ROOT, "python") + (
        os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    return subprocess.run([sys.executable, "-m", "wetgran"] + args, capture_output=True,
                          text=True, env=env, cwd=ROOT)


def check_argv(argv):
    """The command that checks ARGV (wetgran ... without the 'wetgran') without running it."""
    if argv[0] == "study":
        return argv + ["--show"]
    if argv[:2] == ["campaign", "run"]:
        out, k = ["campaign", "check"], 2
        while k < len(argv):
            if argv[k] in RUN_ONLY:
                k += 1 + RUN_ONLY[argv[k]]
                continue
            out.append(argv[k])
            k += 1
        return out
    words = [a for a in argv[:2] if not a.startswith("-")]
    return words[:1] + ([words[1]] if argv[0] in ("ensemble", "slices") else []) + ["--help"]


class Atlas(unittest.TestCase):
    def test_every_figure_has_a_row(self):
        have = rows()
        self.assertEqual(sorted(have, key=lambda f: tuple(map(int, f.split(".")))), FIGURES)
        for fig, (cell, line) in have.items():
            status = re.findall(r"\*(ensemble|running|gallery|measured, not drawn|missing)\*",
                                line)
            self.assertTrue(status, f"Fig. {fig}: no status")
            if not commands(cell):
                self.assertIn("*missing*", line, f"Fig. {fig}: no command and not missing")

    def test_every_command_is_accepted(self):
        checked = set()
        for fig, (cell, _) in rows().items():
            for command in commands(cell):
                argv = check_argv(shlex.split(command)[1:])
                if tuple(argv) in checked:
                    continue
                checked.add(tuple(argv))
                done = wetgran(argv)
                self.assertEqual(done.returncode, 0, f"Fig. {fig}: `{command}` checked as "
                                 f"{argv}: {done.stdout[-500:]}{done.stderr[-1500:]}")
        self.assertGreater(len(checked), 10)


if __name__ == "__main__":
    unittest.main()
