"""The cortex-m7 build tree and the arm-none-eabi tools that read it."""

import re
import shutil
import subprocess
import sys
from pathlib import Path

from . import exit_codes

ROOT = Path(__file__).resolve().parent.parent.parent
DEFAULT_BUILD = ROOT / "build" / "cortex-m7"


class UsageError(Exception):
    """What the user must fix before a report can be made (exit code kUsage)."""


def run(cmd, stdin=None):
    return subprocess.run(cmd, check=True, text=True, capture_output=True, input=stdin).stdout


def cache_value(cache_text, name):
    """The value of NAME:TYPE=value in a CMakeCache.txt, or None."""
    m = re.search(rf"^{re.escape(name)}:\w+=(.*)$", cache_text, re.M)
    return m.group(1) if m else None


class BuildTree:
    """The files of a configured cortex-m7 build that the report reads."""

    def __init__(self, path):
        self.path = Path(path)
        cache = self.path / "CMakeCache.txt"
        if not cache.exists():
            raise UsageError(f"{self.path} is not configured (cmake --preset cortex-m7)")
        self.cache = cache.read_text()
        if "arm-none-eabi" not in self.cache:
            raise UsageError(f"{self.path} is not a Cortex-M7 (arm-none-eabi) build")

    def value(self, name):
        return cache_value(self.cache, name)

    def find(self, pattern, what, under=None):
        folder = under or self.path
        hits = sorted(folder.glob(pattern))
        if not hits:
            raise UsageError(f"{what} not found under {folder} ({pattern})")
        return hits

    @property
    def fsw_dir(self):
        return self.path / "fsw" / "CMakeFiles" / "acs_fsw.dir"

    def fsw_objects(self):
        return self.find("**/*.obj", "objects of acs_fsw", self.fsw_dir)

    def call_graphs(self):
        return self.find("**/*.ci", "call graphs (-fcallgraph-info=su) of acs_fsw", self.fsw_dir)

    def image_call_graphs(self):
        """The call graphs of the flight image acs-fsw-m7: its main loop, the link codec and
        acs_fsw."""
        return (self.call_graphs()
                + self.find("**/*.ci", "call graphs of acs_link", self.path / "fsw" / "link")
                + self.find("**/acs-fsw-m7.dir/**/*.ci", "call graphs of acs-fsw-m7"))

    def sizeof_probe(self):
        return self.find("**/acs_sizeof_probe.dir/**/*.obj", "the sizeof probe")[0]

    def image(self, name="acs_pil"):
        return self.path / "bin" / f"{name}.elf"

    def compare_configured(self):
        """True when the build has the PIL comparison image (the host tool was found when it
        was configured): its CTest entry then runs pil_compare.cmake."""
        tests = self.path / "tests" / "target" / "CTestTestfile.cmake"
        return tests.exists() and "pil_compare.cmake" in tests.read_text()

    def host_tool(self):
        bin_dir = self.value("ACS_HOST_BIN")
        return (Path(bin_dir) if bin_dir else ROOT / "build" / "bin") / "acs-pil-record"


def configure_and_build(path, no_build):
    """The build tree at PATH, configured (default tree only) and built unless NO_BUILD."""
    path = Path(path)
    if not (path / "CMakeCache.txt").exists() and not no_build:
        if path.resolve() != DEFAULT_BUILD.resolve():
            raise UsageError(f"{path} is not configured; configure it with the cortex-m7 toolchain")
        subprocess.run(["cmake", "--preset", "cortex-m7"], cwd=ROOT, check=True,
                       stdout=subprocess.DEVNULL)
    tree = BuildTree(path)
    if not no_build:
        targets = ["acs_fsw", "acs_sizeof_probe", "acs_pil", "acs-fsw-m7"]
        if tree.compare_configured():
            targets.append("acs_pil_compare")
        subprocess.run(["cmake", "--build", str(path), "--target", *targets], check=True,
                       stdout=subprocess.DEVNULL)
    return tree


class Toolchain:
    """arm-none-eabi-<tool> next to the compiler the build TREE was configured with (with no
    tree: on the PATH); each method returns what the tool printed."""

    def __init__(self, tree):
        self.tree = tree
        self.paths = {}

    def tool(self, name):
        if name not in self.paths:
            self.paths[name] = self._locate(name)
        return self.paths[name]

    def _locate(self, name):
        compiler = self.tree.value("CMAKE_CXX_COMPILER") if self.tree else None
        if compiler:
            candidate = Path(compiler).with_name(f"arm-none-eabi-{name}")
            if candidate.exists():
                return str(candidate)
        found = shutil.which(f"arm-none-eabi-{name}")
        if not found:
            raise UsageError(f"arm-none-eabi-{name} not found")
        return found

    def compiler_version(self):
        return run([self.tool("g++"), "--version"]).splitlines()[0]

    def size_berkeley(self, path):
        return run([self.tool("size"), "-B", str(path)])

    def size_sysv(self, path):
        return run([self.tool("size"), "-A", "-d", str(path)])

    def nm_sizes(self, paths):
        """nm -S --defined-only over PATHS (with a "file:" header per file when several)."""
        return run([self.tool("nm"), "-S", "--defined-only", *map(str, paths)])

    def demangle(self, symbols):
        """The demangled name of each symbol, in order (c++filt leaves C names alone)."""
        out = run([self.tool("c++filt")], stdin="".join(f"{s}\n" for s in symbols))
        return out.splitlines()

    def disassemble(self, image):
        return run([self.tool("objdump"), "-d", "--no-show-raw-insn", str(image)])


def die(message):
    print(f"target-report: {message}", file=sys.stderr)
    sys.exit(exit_codes.USAGE)
