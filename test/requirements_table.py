#!/usr/bin/python3
"""Unit test (no master): launch_free_scripts/requirements.list, which setup.sh installs from and
`setup.sh --check` verifies, names a Debian package for everything the sources use. It reads the
sources themselves: the imports of every Python file under launch_free_scripts/ and test/ (and of
the Python heredocs and `python3 -c` snippets in the shell scripts), the programs the shell
scripts and the Python tests call, the ROS nodes that scripts, launch files and rostests start,
and the headers the C++ sources include. Anything that is neither the package's own, the
standard library, a shell builtin nor a file of an Essential Debian package must have a line."""
import ast
import functools
import json
import os
import re
import subprocess
import sys
import sysconfig
import unittest
import xml.etree.ElementTree as ET

import rosunit

REPO = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
TABLE = os.path.join(REPO, "launch_free_scripts", "requirements.list")
KINDS = {"python", "exec", "cmake", "pkgconfig", "header", "node", "msg", "file"}
OWN_PACKAGE = "rrt_replanner"
SHELL_SCRIPTS = sorted(
    [os.path.join(REPO, "launch_free_scripts", f)
     for f in os.listdir(os.path.join(REPO, "launch_free_scripts")) if f.endswith(".sh")] +
    [os.path.join(REPO, ".ci", "run")])
# Commands that run their argument as a command; the options they take before it.
WRAPPERS = {"exec": set(), "command": set(), "env": set(), "nice": {"-n"}, "sudo": set()}


def table():
    """{kind: {requirement: package}} from requirements.list; raises on a malformed line."""
    rows = {kind: {} for kind in KINDS}
    with open(TABLE) as f:
        for number, line in enumerate(f, 1):
            words = line.split("#", 1)[0].split() if not line.lstrip().startswith("#") else []
            if not words:
                continue
            if len(words) != 3 or words[0] not in KINDS:
                raise ValueError("%s:%d: want KIND REQUIREMENT PACKAGE with KIND one of %s: %r"
                                 % (TABLE, number, sorted(KINDS), line.strip()))
            rows[words[0]][words[1]] = words[2]
    return rows


def relative(path):
    return os.path.relpath(path, REPO)


def files_under(folder, suffixes):
    for root, _, names in os.walk(os.path.join(REPO, folder)):
        for name in sorted(names):
            if name.endswith(suffixes):
                yield os.path.join(root, name)


# --- Python ----------------------------------------------------------------------------------------

def is_stdlib(module):
    if hasattr(sys, "stdlib_module_names"):  # Python 3.10 and later
        return module in sys.stdlib_module_names
    if module in sys.builtin_module_names:
        return True
    import importlib.util
    spec = importlib.util.find_spec(module)
    origin = (spec.origin or "") if spec else ""
    return origin.startswith(sysconfig.get_paths()["stdlib"]) and "-packages" not in origin


def imports(source, path, first_line=1):
    """(top-level module, 'file:line') for each absolute import in Python `source`, which
    starts at line `first_line` of `path`."""
    for node in ast.walk(ast.parse(source, path)):
        where = "%s:%d" % (path, first_line + node.lineno - 1) if hasattr(node, "lineno") else ""
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name.split(".")[0], where
        elif isinstance(node, ast.ImportFrom) and node.level == 0:
            yield node.module.split(".")[0], where


def subprocess_programs(source, where):
    """(program, 'file:line') for each subprocess call whose command is a literal list."""
    for node in ast.walk(ast.parse(source, where)):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and
                isinstance(node.func.value, ast.Name) and node.func.value.id == "subprocess" and
                node.args and isinstance(node.args[0], ast.List) and node.args[0].elts and
                isinstance(node.args[0].elts[0], ast.Constant)):
            yield node.args[0].elts[0].value, "%s:%d" % (where, node.lineno)


def python_files():
    for folder in ("launch_free_scripts", "test"):
        for path in files_under(folder, (".py",)):
            yield path


# --- shell, through shfmt's parser ---------------------------------------------------------------

@functools.lru_cache(maxsize=None)
def shell_tree(path):
    with open(path) as f:
        # -tojson: the spelling older shfmt releases know too (newer ones also take --to-json).
        out = subprocess.run(["shfmt", "-tojson"], stdin=f, capture_output=True, text=True)
    if out.returncode != 0:
        raise AssertionError("shfmt cannot parse %s: %s" % (relative(path), out.stderr.strip()))
    return json.loads(out.stdout)


def nodes_of(tree, node_type):
    """Every node of the shfmt tree of `node_type`: its Type, or "Stmt" (a statement, the one
    node without a Type: a command with its redirections)."""
    stack = [tree]
    while stack:
        node = stack.pop()
        if isinstance(node, dict):
            if node.get("Type") == node_type or (node_type == "Stmt" and "Cmd" in node):
                yield node
            stack.extend(node.values())
        elif isinstance(node, list):
            stack.extend(node)


def literal(word):
    """The text of a shell word that has no expansion in it, else None."""
    text = ""
    for part in word.get("Parts", []):
        # shfmt leaves out empty fields: '' has no Value.
        if part.get("Type") in ("Lit", "SglQuoted"):
            text += part.get("Value", "")
        elif part.get("Type") == "DblQuoted" and all(
                p.get("Type") == "Lit" for p in part.get("Parts", [])):
            text += "".join(p.get("Value", "") for p in part.get("Parts", []))
        else:
            return None
    return text


def command_words(call):
    """The literal words of a simple command after its wrappers (exec, env, nice ...)."""
    words = [literal(w) for w in call.get("Args", [])]
    while words and words[0] in WRAPPERS:
        wrapper = words.pop(0)
        if wrapper == "command" and words and words[0].startswith("-"):
            return []  # command -v NAME asks, it does not run
        while words and words[0] is not None and (
                words[0].startswith("-") or (wrapper == "env" and "=" in words[0])):
            option = words.pop(0)
            if option in WRAPPERS[wrapper] and words:
                words.pop(0)
    return words


def shell_calls(path):
    """(words, 'file:line') of each simple command in the script whose name is literal."""
    for call in nodes_of(shell_tree(path), "CallExpr"):
        words = command_words(call)
        if words and words[0]:
            yield words, "%s:%d" % (relative(path), call["Pos"]["Line"])


def shell_functions():
    names = set()
    for path in SHELL_SCRIPTS:
        names |= {f["Name"]["Value"] for f in nodes_of(shell_tree(path), "FuncDecl")}
    return names


def python_snippets(path):
    """(source, file, first line) of each Python heredoc (`python3 - <<'PY'`) and
    `python3 -c '...'` in the script."""
    for stmt in nodes_of(shell_tree(path), "Stmt"):
        call = stmt.get("Cmd") or {}
        if call.get("Type") != "CallExpr":
            continue
        words = [literal(w) for w in call.get("Args", [])]
        if not words or not words[0] or os.path.basename(words[0]) != "python3":
            continue
        for redirect in stmt.get("Redirs") or []:
            if redirect.get("Hdoc"):
                hdoc = redirect["Hdoc"]
                yield literal(hdoc) or "", relative(path), hdoc["Pos"]["Line"]
        if "-c" in words[1:-1]:
            yield words[words.index("-c") + 1] or "", relative(path), stmt["Pos"]["Line"]


def builtins():
    out = subprocess.run(["bash", "-c", "compgen -b; compgen -k"], capture_output=True, text=True)
    return set(out.stdout.split())


def essential_programs():
    """The programs of Debian's Essential packages: there on every Debian and Ubuntu system."""
    out = subprocess.run(["dpkg-query", "-W", "-f", "${Package} ${Essential}\n"],
                         capture_output=True, text=True)
    packages = [line.split()[0] for line in out.stdout.splitlines() if line.endswith(" yes")]
    files = subprocess.run(["dpkg", "-L"] + packages, capture_output=True, text=True).stdout
    return {os.path.basename(f) for f in files.splitlines()
            if re.match(r"^(/usr)?/s?bin/[^/]+$", f)}


# --- nodes from launch files and rostests --------------------------------------------------------

def launch_nodes():
    """('pkg/type', 'file') for each <node> and <test> of launch/ and test/."""
    for path in list(files_under("launch", (".launch",))) + list(files_under("test", (".test",))):
        for element in ET.parse(path).getroot().iter():
            if element.tag in ("node", "test") and "pkg" in element.attrib:
                yield "%s/%s" % (element.get("pkg"), element.get("type")), relative(path)


class RequirementsTable(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.table = table()

    def assert_listed(self, missing, kind):
        def place(entry):  # file, then line number
            path, _, line = entry.split(" ", 1)[0].partition(":")
            return path, int(line) if line.isdigit() else 0
        missing = sorted(set(missing), key=place)
        if missing:
            self.fail("no %r line in %s for:\n  %s" % (kind, relative(TABLE), "\n  ".join(missing)))

    def test_python_imports_have_a_line(self):
        listed = {name.split(".")[0] for name in self.table["python"]}
        sources = [(open(p).read(), relative(p), 1, os.path.dirname(p)) for p in python_files()]
        sources += [(source, path, line, None) for script in SHELL_SCRIPTS
                    for source, path, line in python_snippets(script)]
        self.assertGreater(len(sources), 5)
        missing = []
        for source, path, first_line, folder in sources:
            for module, line in imports(source, path, first_line):
                own = module == OWN_PACKAGE or (
                    folder is not None and os.path.exists(os.path.join(folder, module + ".py")))
                if not (own or is_stdlib(module) or module in listed):
                    missing.append("%s imports %s" % (line, module))
        self.assert_listed(missing, "python")

    def test_programs_called_have_a_line(self):
        known = builtins() | shell_functions() | essential_programs() | set(self.table["exec"])
        calls = [(words[0], where) for path in SHELL_SCRIPTS for words, where in shell_calls(path)]
        calls += [c for p in python_files() for c in subprocess_programs(open(p).read(), p)]
        self.assertGreater(len(calls), 20)
        missing = []
        for program, where in calls:
            if program.startswith("/"):
                # An absolute program (/usr/bin/python3) is the program of that name.
                program = os.path.basename(program)
            elif "/" in program:
                continue  # one of the package's own scripts, relative to the repository
            if program not in known:
                missing.append("%s calls %s" % (where, program))
        self.assert_listed(missing, "exec")

    def test_nodes_started_have_a_line(self):
        started = [("%s/%s" % (w[1], w[2]), where) for path in SHELL_SCRIPTS
                   for w, where in shell_calls(path) if w[0] == "rosrun" and len(w) > 2]
        started += list(launch_nodes())
        self.assertGreater(len(started), 5)
        missing = ["%s starts %s" % (where, node) for node, where in started
                   if not node.startswith(OWN_PACKAGE + "/") and node not in self.table["node"]]
        self.assert_listed(missing, "node")

    def test_cpp_includes_have_a_line(self):
        # The first folder of each listed header (ros/ros.h: ros), or the header itself.
        listed = {name.split("/")[0] for name in self.table["header"]}
        missing = []
        count = 0
        for folder in ("src", "include", "test"):
            for path in files_under(folder, (".cpp", ".h")):
                for number, line in enumerate(open(path), 1):
                    match = re.match(r"\s*#\s*include\s*<([^>]+)>", line)
                    if not match:
                        continue
                    count += 1
                    header = match.group(1)
                    if "/" not in header and "." not in header:
                        continue  # the C++ standard library: <vector>, <cmath>
                    first = header.split("/")[0]
                    if first != OWN_PACKAGE and first not in listed:
                        missing.append("%s:%d includes <%s>" % (relative(path), number, header))
        self.assertGreater(count, 50)
        self.assert_listed(missing, "header")


if __name__ == "__main__":
    rosunit.unitrun(OWN_PACKAGE, "requirements_table", RequirementsTable)
