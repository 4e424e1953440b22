"""The Python package installs as a user installs it (docs/python.md, "Installing"): in a
venv made with --system-site-packages, `pip install --no-build-isolation --no-deps .` and
`python3 -m build --no-isolation --wheel` work offline with Debian's interpreter; the
installed package imports from another folder, has its version, stubs and py.typed; an
extension built for another interpreter is named as such. The CMake build tree given is
reused (TESTBED_BUILD_DIR), so the C++ is not built again."""

import argparse
import os
import re
import shutil
import subprocess
import sys
import zipfile


def run(cmd, **kw):
    print("+", " ".join(cmd), flush=True)
    return subprocess.run(cmd, check=True, text=True, capture_output=True, **kw)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--source", required=True)
    ap.add_argument("--build", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--shared-python", required=True)
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    env = dict(os.environ, TESTBED_BUILD_DIR=a.build, PIP_NO_INDEX="1")
    env.pop("PYTHONPATH", None)
    venv = os.path.join(a.work, "venv")
    run([sys.executable, "-m", "venv", "--system-site-packages", venv])
    python = os.path.join(venv, "bin", "python")
    run([python, "-m", "pip", "install", "--no-build-isolation", "--no-deps", a.source], env=env)

    # From another folder, with Gymnasium from ../shared/python (the declared dependency
    # cannot be fetched here).
    with open(os.path.join(a.source, "CMakeLists.txt")) as f:
        version = re.search(r"project\(testbed VERSION ([0-9.]+)", f.read()).group(1)
    probe = (
        "import os, testbed\n"
        f"assert testbed.__version__ == {version!r}, testbed.__version__\n"
        f"assert testbed.__file__.startswith({venv!r}), testbed.__file__\n"
        "here = os.path.dirname(testbed.__file__)\n"
        "assert os.path.exists(os.path.join(here, 'py.typed'))\n"
        "assert os.path.exists(os.path.join(here, '_testbed.pyi'))\n"
        "env = testbed.AcrobotV1()\n"
        "env.reset(seed=1)\n"
        "assert env.step(1)[1] == -1.0\n"
        "try:\n"
        "    import gymnasium\n"
        "except ImportError:  # optional: testbed runs on its own spaces without it\n"
        "    gymnasium = None\n"
        "if gymnasium is not None:\n"
        "    env = gymnasium.make('testbed/Acrobot-v1')\n"
        "    env.reset(seed=1)\n"
        "    assert env.step(1)[1] == -1.0\n"
        "print('installed', testbed.__version__, 'with' if gymnasium else 'without', 'Gymnasium')\n"
    )
    print(run([python, "-c", probe], cwd=a.work,
              env=dict(env, PYTHONPATH=a.shared_python)).stdout.strip())

    wheels = os.path.join(a.work, "wheels")
    run([python, "-m", "build", "--no-isolation", "--wheel", "--outdir", wheels, a.source],
        env=env)
    (wheel,) = os.listdir(wheels)
    names = zipfile.ZipFile(os.path.join(wheels, wheel)).namelist()
    for needed in ("testbed/__init__.py", "testbed/py.typed", "testbed/_testbed.pyi",
                   "testbed/_build_info.py"):
        assert needed in names, (needed, names)
    assert any(re.fullmatch(r"testbed/_testbed\.cpython-.*\.so", n) for n in names), names

    # An extension for another interpreter: the package says which, not "partially
    # initialized module". A copy of the installed package whose extension does not load
    # and whose build info names Python 3.99.
    site = subprocess.run([python, "-c", "import testbed, os; print(os.path.dirname("
                           "testbed.__file__))"], check=True, text=True, capture_output=True,
                          cwd=a.work, env=env).stdout.strip()
    other = os.path.join(a.work, "other", "testbed")
    shutil.copytree(site, other)
    for name in os.listdir(other):
        if name.startswith("_testbed.") and name.endswith(".so"):
            with open(os.path.join(other, name), "w") as f:
                f.write("not an extension of this interpreter\n")
    with open(os.path.join(other, "_build_info.py"), "w") as f:
        f.write('PYTHON = "3.99.0"\nEXECUTABLE = "/usr/bin/python3.99"\n')
    r = subprocess.run([python, "-c", "import testbed"], text=True, capture_output=True,
                       cwd=os.path.dirname(other), env=env)
    assert r.returncode != 0
    assert "built for Python 3.99.0 (/usr/bin/python3.99); this is Python 3." in r.stderr, r.stderr
    print("ok: pip install, python3 -m build, the installed package, the interpreter message")


if __name__ == "__main__":
    main()
