#!/usr/bin/python3
"""The demo from an install space alone (launch_free_scripts/test.sh runs it on what catkin_make
install and colcon build install). The install space must hold everything: no link in it leads
out of it, no file in it names a path of the checkout outside it (the URDF folder, the worlds, the
scripts), and in an environment made only of the install space's setup file (and the system's
ROS), with the checkout off the package path, `roslaunch rrt_replanner demo.launch` on a short
world reaches the goal. Prints what is wrong and exits 1; exits 0 when all holds.

    install_space_demo.py SETUP --checkout REPO [--time-limit WALL_SECONDS]

SETUP is the install space's setup file, which bash sources: catkin's <prefix>/setup.bash, or
colcon's <install-base>/setup.sh (without colcon's bash extension it makes no setup.bash). The
files checked are those of the folder it is in.
"""
import argparse
import json
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile

PACKAGE = "rrt_replanner"
WORLD = "short_crossing.yaml"  # demo_script.test's world: the goal in well under a minute


def links_out_of(prefix):
    """The links below prefix that lead outside it (or nowhere)."""
    bad = []
    for root, dirs, files in os.walk(prefix):
        for name in dirs + files:
            path = os.path.join(root, name)
            if os.path.islink(path):
                target = os.path.realpath(path)
                if not (target.startswith(prefix + os.sep) and os.path.exists(target)):
                    bad.append("%s -> %s" % (path, os.readlink(path)))
    return bad


# Where a path named in a file ends.
PATH_END = re.compile(rb"[\x00-\x20\"'`;:,(){}\[\]<>$=]")
# Names, not data: the source file names the logging macros compile in (__FILE__), and those
# Python's byte code keeps for its tracebacks.
HARMLESS = (".cpp", ".h")


def checkout_paths_in(prefix, checkout):
    """(file, path) for each path of the checkout outside prefix that a file below prefix names:
    a compiled-in source folder, a script's way back to the sources."""
    needle = (checkout + os.sep).encode()
    bad = set()
    for root, _, files in os.walk(prefix):
        for name in files:
            path = os.path.join(root, name)
            if os.path.islink(path) or name.endswith(".pyc"):
                continue
            with open(path, "rb") as f:
                data = f.read()
            start = data.find(needle)
            while start >= 0:
                end = PATH_END.search(data, start)
                named = data[start:end.start() if end else len(data)].decode(errors="replace")
                if not ((named + os.sep).startswith(prefix + os.sep) or named.endswith(HARMLESS)):
                    bad.add((path, named))
                start = data.find(needle, start + len(needle))
    return sorted(bad)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def clean_environment(home):
    """What a new login on the machine has: no ROS, no workspace; the master on a free port."""
    return {"HOME": home, "PATH": "/usr/bin:/bin", "LANG": "C.UTF-8", "ROS_HOME": home,
            "ROS_MASTER_URI": "http://127.0.0.1:%d" % free_port(), "ROS_HOSTNAME": "127.0.0.1"}


def in_install_space(setup, command, env, timeout, cwd):
    """Runs bash `command` after sourcing setup in env; (status, stdout, stderr)."""
    script = 'source "$1" && shift && eval "$@"'
    proc = subprocess.Popen(["/bin/bash", "-c", script, "bash", setup, command], env=env,
                            cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGINT)  # roslaunch stops its nodes and its master on it
        try:
            out, err = proc.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            out, err = proc.communicate()
        err += "\n(timed out after %.0f s)" % timeout
        return None, out, err
    return proc.returncode, out, err


def package_path_problems(setup, checkout, prefix, env, home):
    """What is wrong with the package path the install space's setup file makes."""
    status, out, err = in_install_space(
        setup, 'echo "$ROS_PACKAGE_PATH"; rospack find ' + PACKAGE, env, 60, home)
    if status != 0:
        return ["the setup file or rospack failed (%s): %s" % (status, err.strip()[-500:])]
    lines = out.strip().splitlines()
    problems = ["the package path has the checkout's %s" % entry
                for entry in lines[0].split(":")
                if (entry + os.sep).startswith(checkout + os.sep)
                and not (entry + os.sep).startswith(prefix + os.sep)]
    # <prefix>/share/rrt_replanner; colcon's isolated layout puts a prefix per package below it.
    found = os.path.realpath(lines[-1]) if len(lines) > 1 else ""
    if not (found.startswith(prefix + os.sep) and found.endswith(os.path.join("share", PACKAGE))):
        problems.append("rospack finds %s at '%s', not in %s" % (PACKAGE, found, prefix))
    return problems


def demo_problems(setup, env, home, time_limit):
    """What went wrong in the demo: roslaunch demo.launch on WORLD, the monitor's JSON verdict.
    The robot is in a namespace, its frames prefixed: sim.launch then runs prefix_urdf.py too."""
    command = ('roslaunch %s demo.launch seed:=1 ns:=husky_a frame_prefix:=husky_a/ '
               'world:="$(rospack find %s)/worlds/%s"' % (PACKAGE, PACKAGE, WORLD))
    status, out, err = in_install_space(setup, command, env, time_limit, home)
    summaries = [line for line in out.splitlines() if line.startswith('{"')]
    if not summaries:
        return ["no summary from the monitor (roslaunch status %s); its output ends:\n%s\n%s"
                % (status, out[-1500:], err[-1500:])]
    summary = json.loads(summaries[-1])
    if not summary.get("reached_goal"):
        return ["the demo did not reach the goal: %s" % summaries[-1]]
    print("demo from the install space: %s" % summaries[-1])
    return []


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("setup")
    parser.add_argument("--checkout", required=True, help="the repository's folder")
    parser.add_argument("--time-limit", type=float, default=240.0, help="wall seconds, demo")
    args = parser.parse_args()
    setup = os.path.realpath(args.setup)
    if not os.path.isfile(setup):
        print("install_space_demo.py: no setup file '%s'" % args.setup, file=sys.stderr)
        return 2
    prefix = os.path.dirname(setup)
    checkout = os.path.realpath(args.checkout)

    problems = ["a link leads out of the install space: " + link for link in links_out_of(prefix)]
    problems += ["%s names the checkout's %s" % pair for pair in checkout_paths_in(prefix, checkout)]
    with tempfile.TemporaryDirectory() as home:
        env = clean_environment(home)
        problems += package_path_problems(setup, checkout, prefix, env, home)
        if not problems:
            problems += demo_problems(setup, env, home, args.time_limit)
    for problem in problems:
        print("install_space_demo.py: " + problem, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
