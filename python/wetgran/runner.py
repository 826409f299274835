"""Running LAMMPS from the Python tools (the wetgran package, bench/): one place for the command line,
the Open MPI environment, the check of the -var names, the error tail and the loop time.

    from wetgran import runner as wl
    cmd = wl.command(lmp, "in.stage", {"pstar": "0.1"}, log="stage.log", np=2)
    result = wl.run(cmd, cwd=folder, log="stage.log", label="stage 3")
    wl.loop_time(result.output)

command() refuses a variable that the input script does not know: LAMMPS takes
`-var NAME VALUE` for any NAME and an input that never mentions NAME then runs with its own
default, so a misspelt name would go unnoticed. The script and the files it includes (also
through `if ... then "include ..."`, with ${...} in the path resolved from the variables
given and the index-style defaults) are read for the variables they declare
(`variable NAME index ...`) and those they use without declaring them (${NAME}, $N, v_NAME:
to be given on the command line); any other name is an error (LammpsError) naming it and
the known ones. When an include path cannot be resolved the check is not made (what that
file declares is unknown).
"""

import os
import re
import shutil
import subprocess
import threading
import time

# Open MPI refuses to run as root unless told (containers, CI); set only where not set
MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"}

LOOP_RE = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with "
                     r"(\d+) atoms")
ERROR_TAIL_LINES = 12


class LammpsError(Exception):
    """A LAMMPS run that cannot start or that failed, or a -var the script does not know."""


def environment(base=None, **extra):
    """The environment of a LAMMPS run: base (os.environ) with MPI_ENV where unset, then
    extra (NAME=value; None removes NAME)."""
    env = dict(os.environ if base is None else base)
    for key, value in MPI_ENV.items():
        env.setdefault(key, value)
    for key, value in extra.items():
        if value is None:
            env.pop(key, None)
        else:
            env[key] = value
    return env


# ------------------------------------------------------------------ the script's variables

def _logical_lines(text):
    """The commands of an input: '&' continuations joined, comments (# outside quotes)
    removed."""
    lines, pending = [], ""
    for raw in text.splitlines():
        line = _strip_comment(raw).rstrip()
        if line.endswith("&"):
            pending += line[:-1] + " "
            continue
        lines.append(pending + line)
        pending = ""
    if pending:
        lines.append(pending)
    return [l.strip() for l in lines if l.strip()]


def _strip_comment(line):
    quote = None
    i = 0
    while i < len(line):
        if line.startswith('"""', i):
            if quote in (None, '"""'):
                quote = None if quote else '"""'
            i += 3
            continue
        c = line[i]
        if c in "'\"" and quote in (None, c):
            quote = None if quote else c
        elif c == "#" and quote is None:
            return line[:i]
        i += 1
    return line


def _words(line):
    """The words of a command, quoted words ("...", '...', \"\"\"...\"\"\") whole, unquoted."""
    words, i, n = [], 0, len(line)
    while i < n:
        if line[i].isspace():
            i += 1
            continue
        for q in ('"""', '"', "'"):
            if line.startswith(q, i):
                end = line.find(q, i + len(q))
                end = n if end < 0 else end
                words.append(line[i + len(q):end])
                i = end + len(q)
                break
        else:
            j = i
            while j < n and not line[j].isspace():
                j += 1
            words.append(line[i:j])
            i = j
    return words


_REF_RE = re.compile(r"\$\{(\w+)\}|\$([A-Za-z0-9_])|\bv_(\w+)")


def _substitute(word, values):
    """word with ${NAME} and $N replaced from values; None when a name is unknown."""
    missing = []

    def repl(m):
        name = m.group(1) or m.group(2)
        if name not in values:
            missing.append(name)
            return ""
        return str(values[name])
    out = re.sub(r"\$\{(\w+)\}|\$([A-Za-z0-9_])(?![({])", repl, word)
    return None if missing else out


class ScriptVariables:
    """What an input script (and what it includes) does with variables: declared (name ->
    the style of its first declaration), used (names referenced), values (the -var values
    given, else the value of the first index or string declaration), files read, unresolved
    (include paths that could not be resolved)."""

    def __init__(self):
        self.declared, self.used, self.files, self.unresolved = {}, set(), [], []
        self.values = {}

    @property
    def known(self):
        """The names a -var may set: the index-style ones and those used but not declared."""
        return sorted({n for n, s in self.declared.items() if s == "index"} |
                      {n for n in self.used if n not in self.declared})


def script_variables(script, variables=None, cwd=None):
    """ScriptVariables of the input file script (paths relative to cwd, as LAMMPS resolves
    them), given the -var values variables."""
    cwd = cwd or os.getcwd()
    given = {k: str(v) for k, v in (variables or {}).items()}
    info = ScriptVariables()
    values = info.values
    values.update(given)

    def read(path):
        full = path if os.path.isabs(path) else os.path.join(cwd, path)
        full = os.path.normpath(full)
        if full in info.files:
            return
        try:
            with open(full) as f:
                text = f.read()
        except OSError as err:
            raise LammpsError(f"cannot read the input {full}: {err.strerror}") from None
        info.files.append(full)
        for line in _logical_lines(text):
            command_(line)

    def command_(line):
        for m in _REF_RE.finditer(line):
            info.used.add(m.group(1) or m.group(2) or m.group(3))
        w = _words(line)
        if not w:
            return
        if w[0] == "variable" and len(w) >= 3:
            name, style = w[1], w[2]
            if style != "delete":
                info.declared.setdefault(name, style)
            # index-style: a -var value wins, else the first declaration (as in LAMMPS)
            if style in ("index", "string") and len(w) >= 4 and name not in values:
                values[name] = w[3]
        elif w[0] == "include" and len(w) >= 2:
            include(w[1])
        elif w[0] == "jump" and len(w) >= 2 and w[1] != "SELF":
            include(w[1])
        elif w[0] == "if":
            # if "cond" then "cmd" "cmd" elif "cond" "cmd" ... else "cmd"
            expect_cond = False
            for word in w[2:]:
                if word in ("then", "else"):
                    expect_cond = False
                elif word == "elif":
                    expect_cond = True
                elif expect_cond:
                    expect_cond = False
                else:
                    command_(word)

    def include(word):
        path = _substitute(word, values)
        if path is None:
            info.unresolved.append(word)
        else:
            read(path)

    read(script)
    return info


def check_variables(script, variables, cwd=None):
    """LammpsError when a name of variables is not known to script (see the module's
    description)."""
    if not variables:
        return
    info = script_variables(script, variables, cwd)
    if info.unresolved:
        return
    known = set(info.known)
    unknown = [n for n in variables if n not in known]
    if unknown:
        names = ", ".join(f"'{n}'" for n in unknown)
        raise LammpsError(f"{script}: no variable {names} (-var sets only variables the input "
                          f"uses; known: {' '.join(info.known)})")


# ------------------------------------------------------------------------ the command line

def command(lmp, script, variables=None, log=None, screen=None, echo=None, nocite=True,
            np=1, mpirun="mpirun", mpi_args=(), args=(), prefix=(), cwd=None, check=True):
    """The argument list of one LAMMPS run: [prefix] [mpirun -np NP mpi_args] lmp -in script
    [-log log] [-screen screen] [-echo echo] [-nocite] [-var NAME VALUE ...] [args].
    check: refuse a variable the script does not know (LammpsError)."""
    variables = {k: str(v) for k, v in (variables or {}).items()}
    if check:
        check_variables(script, variables, cwd)
    cmd = [lmp, "-in", script]
    for flag, value in (("-log", log), ("-screen", screen), ("-echo", echo)):
        if value is not None:
            cmd += [flag, value]
    if nocite:
        cmd.append("-nocite")
    for key, value in variables.items():
        cmd += ["-var", key, value]
    cmd += list(args)
    if np > 1:
        cmd = [mpirun, "-np", str(np)] + list(mpi_args) + cmd
    return list(prefix) + cmd


def thread_args(threads):
    """The LAMMPS switches of `threads` OpenMP threads per rank: every style with an /omp
    variant (pair wetgran/omp, fix nve/sphere/omp) takes them; none for one thread."""
    return ["-sf", "omp", "-pk", "omp", str(threads)] if threads > 1 else []


def mpi_binding(np, threads, oversubscribe=False):
    """Open MPI's options for np ranks of `threads` threads each: each rank bound to its
    own `threads` cores (--map-by slot:PE=T), so that ranks x threads fit the cores."""
    out = ["--oversubscribe"] if oversubscribe else []
    if np > 1 and threads > 1:
        out += ["--map-by", f"slot:PE={threads}", "--bind-to", "core"]
    return out


_HELP = {}


def lammps_help(lmp):
    """What the LAMMPS binary's `-h` lists (cached per binary): {"packages": the installed
    packages, "styles": {kind: style names}} with kind pair, fix, compute, ... in lower case."""
    if lmp not in _HELP:
        text = subprocess.run([lmp, "-h"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True).stdout
        packages = re.search(r"^Installed packages:\s*\n\s*\n(.*?)\n\s*\n", text, re.M | re.S)
        styles, current = {}, None
        for line in text.splitlines():
            header = re.match(r"^\* (\w+) styles", line)
            if header:
                current = styles.setdefault(header.group(1).lower(), set())
            elif line.startswith(("*", "-")):
                current = None
            elif current is not None:
                current.update(line.split())
        _HELP[lmp] = {"packages": set(packages.group(1).split()) if packages else set(),
                      "styles": styles}
    return _HELP[lmp]


def has_style(lmp, kind, name):
    """Whether the LAMMPS binary lists the style in its `-h` output."""
    return name in lammps_help(lmp)["styles"].get(kind, set())


# ------------------------------------------------------------------------------ the outcome

def error_tail(text, lines=ERROR_TAIL_LINES):
    """The ERROR lines of a LAMMPS output, each with the input line LAMMPS names after it
    (not the echoed commands that only print the word ERROR), the last `lines` of them; the
    last `lines` lines of the text when it has none."""
    errors = [l for l in text.splitlines()
              if ("ERROR" in l and not l.lstrip().startswith(("if ", "print", '"print')))
              or l.startswith(("Last command:", "Last input line:"))]
    return "\n".join((errors or text.splitlines())[-lines:])


def loop_time(text, after=None):
    """The first 'Loop time' line of text (after the marker string `after`, if given): dict
    loop (s), procs, steps, atoms; LammpsError when there is none."""
    if after is not None:
        at = text.find(after)
        if at < 0:
            raise LammpsError(f"no {after} marker in the LAMMPS output")
        text = text[at:]
    m = LOOP_RE.search(text)
    if not m:
        raise LammpsError("no 'Loop time' line in the LAMMPS output" +
                          (f" after {after}" if after else ""))
    return {"loop": float(m.group(1)), "procs": int(m.group(2)), "steps": int(m.group(3)),
            "atoms": int(m.group(4))}


def timing_share(text, section):
    """%total of a row (Pair, Neigh, Modify, ...) of the first timing breakdown in text; nan
    when there is none."""
    m = re.search(rf"^{re.escape(section)}\s*\|.*\|\s*([0-9.]+)\s*$", text, re.M)
    return float(m.group(1)) if m else float("nan")


class Result:
    def __init__(self, returncode, output, log_text, wall):
        self.returncode, self.output, self.log, self.wall = returncode, output, log_text, wall

    @property
    def text(self):
        """The log and the output together (for parsing)."""
        return self.log + self.output


class Child:
    """One LAMMPS process at a time, which another thread (a signal handler) may stop."""

    def __init__(self):
        self.proc = None

    def run(self, cmd, cwd=None, env=None, log=None, label="LAMMPS", check=True,
            preexec_fn=None):
        """Runs cmd (stdout and stderr together in Result.output); log: the path of its log
        file (relative to cwd), read into Result.log. check: LammpsError with the error tail
        when it fails."""
        start = time.time()
        try:
            self.proc = subprocess.Popen(cmd, cwd=cwd, env=environment(env),
                                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                         text=True, preexec_fn=preexec_fn)
        except OSError as err:
            raise LammpsError(f"{label}: cannot run LAMMPS '{cmd[0]}': {err.strerror}") \
                from None
        output, _ = self.proc.communicate()
        rc, self.proc = self.proc.returncode, None
        path = None if log in (None, "none") else (
            log if os.path.isabs(log) or not cwd else os.path.join(cwd, log))
        text = ""
        if path and os.path.exists(path):
            with open(path) as f:
                text = f.read()
        if check and rc != 0:
            where = f", log {path}" if path else ""
            raise LammpsError(f"{label}: LAMMPS failed (exit {rc}){where}:\n"
                              f"{error_tail(text + output)}\ncommand: {' '.join(cmd)}")
        return Result(rc, output, text, time.time() - start)

    def kill(self, wait=30):
        proc = self.proc
        if proc is not None and proc.poll() is None:
            try:
                proc.terminate()
                proc.wait(timeout=wait)
            except (ProcessLookupError, subprocess.TimeoutExpired):
                proc.kill()


class Follow:
    """Calls line(text) for each line appended to the file path while a LAMMPS run writes it
    (a thread polling every `period` s; LAMMPS' `print ... append FILE` closes the file after
    each line, so every line arrives whole); stop() reads the rest and ends the thread."""

    def __init__(self, path, line, period=1.0):
        self.path, self.line, self.period = path, line, period
        self.pos, self.done = 0, threading.Event()
        self.thread = threading.Thread(target=self._loop, daemon=True)

    def __enter__(self):
        self.thread.start()
        return self

    def __exit__(self, *exc):
        self.done.set()
        self.thread.join()

    def _read(self):
        try:
            with open(self.path) as f:
                f.seek(self.pos)
                text = f.read()
        except OSError:
            return
        complete = text[:text.rfind("\n") + 1]
        self.pos += len(complete.encode())
        for text_line in complete.splitlines():
            self.line(text_line)

    def _loop(self):
        while not self.done.wait(self.period):
            self._read()
        self._read()


def snapshot(lmp, folder, env, expect="Large-scale Atomic/Molecular", tries=10, wait=30):
    """Copies lmp and the liblammps.so.0 beside it into folder and puts folder first on
    env's LD_LIBRARY_PATH (it wins over lmp's RUNPATH), so that a benchmark uses one build
    even if build/ is rebuilt meanwhile; the copied lmp once `lmp -h` succeeds and names
    `expect`, trying `tries` times `wait` s apart (the binary may be missing for a moment
    while it is rebuilt); LammpsError after that."""
    lib = os.path.join(os.path.dirname(lmp), "liblammps.so.0")
    os.makedirs(folder, exist_ok=True)
    dst = os.path.join(folder, "lmp")
    why = ""
    for attempt in range(tries):
        try:
            shutil.copy2(lmp, dst)
            if os.path.isfile(lib):
                shutil.copy2(lib, os.path.join(folder, "liblammps.so.0"))
                if not env.get("LD_LIBRARY_PATH", "").startswith(folder + ":") and \
                        env.get("LD_LIBRARY_PATH") != folder:
                    env["LD_LIBRARY_PATH"] = folder + (
                        ":" + env["LD_LIBRARY_PATH"] if env.get("LD_LIBRARY_PATH") else "")
            check = subprocess.run([dst, "-h"], stdout=subprocess.PIPE,
                                   stderr=subprocess.STDOUT, text=True, env=env)
            if check.returncode == 0 and expect in check.stdout:
                return dst
            why = check.stdout.strip()[-200:]
        except OSError as err:
            why = str(err)
        if attempt + 1 < tries:
            print(f"  cannot snapshot {lmp} ({why}); retrying in {wait} s", flush=True)
            time.sleep(wait)
    raise LammpsError(f"no working LAMMPS with '{expect}' at {lmp} ({why})")


def run(cmd, cwd=None, env=None, log=None, label="LAMMPS", check=True):
    """Child().run(...): one LAMMPS run to its end."""
    return Child().run(cmd, cwd=cwd, env=env, log=log, label=label, check=check)
