"""Shared by the tests of tools/target_report: the package on the path, the canned toolchain
output in fixtures/, and a build tree laid out as the cortex-m7 build lays it out.

The fixtures are small hand-written files in the tools' formats. Their figures were chosen
so that every expected value in the tests can be summed by hand from them; the comments in
the tests show the sums."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT / "tools"))
FIXTURES = Path(__file__).resolve().parent / "fixtures"

OBJECTS = ("component.cpp.obj", "controller.cpp.obj")


def fixture_text(name):
    return (FIXTURES / name).read_text()


class CannedToolchain:
    """The methods of target_report.toolchain.Toolchain, answering from fixtures/ (OVERRIDES:
    {fixture name: text} replaces a file). Demangling is the host's c++filt: the Itanium C++
    ABI names demangle the same for every target."""

    def __init__(self, tree, overrides=None):
        self.tree = tree
        self.overrides = overrides or {}

    def text(self, name):
        return self.overrides.get(name) or fixture_text(name)

    def compiler_version(self):
        return "arm-none-eabi-g++ (canned) 12.2.1"

    def size_berkeley(self, path):
        return self.text(f"{Path(path).name}.size-B.txt")

    def size_sysv(self, path):
        return self.text(f"{Path(path).name}.size-A.txt")

    def nm_sizes(self, paths):
        names = [Path(p).name for p in paths]
        return self.text("nm-probe.txt" if names == ["sizeof_probe.cpp.obj"] else "nm-fsw.txt")

    def demangle(self, symbols):
        out = subprocess.run(["c++filt"], input="".join(f"{s}\n" for s in symbols),
                             capture_output=True, text=True, check=True).stdout
        return out.splitlines()

    def disassemble(self, image):
        return self.text(f"{Path(image).name}.objdump.txt")


def make_tree(path, ci_overrides=None):
    """A cortex-m7 build tree at PATH: the cache, the library's objects and call graphs, the
    sizeof probe and the PIL image with its linker map (objects and image empty: only the
    canned toolchain reads them)."""
    path.mkdir(parents=True, exist_ok=True)
    (path / "CMakeCache.txt").write_text(
        "CMAKE_BUILD_TYPE:STRING=Release\n"
        "CMAKE_CXX_COMPILER:FILEPATH=/usr/bin/arm-none-eabi-g++\n")
    src = path / "fsw" / "CMakeFiles" / "acs_fsw.dir" / "src"
    src.mkdir(parents=True)
    for obj in OBJECTS:
        (src / obj).write_bytes(b"")
        ci = obj.replace(".obj", ".ci")
        (src / ci).write_text((ci_overrides or {}).get(ci) or fixture_text(ci))
    probe = path / "tests" / "target" / "CMakeFiles" / "acs_sizeof_probe.dir"
    probe.mkdir(parents=True)
    (probe / "sizeof_probe.cpp.obj").write_bytes(b"")
    (path / "bin").mkdir()
    (path / "bin" / "acs_pil.elf").write_bytes(b"")
    shutil.copy(FIXTURES / "acs_pil.elf.map", path / "bin" / "acs_pil.elf.map")
    return path


@pytest.fixture
def tree_dir(tmp_path):
    return make_tree(tmp_path)


@pytest.fixture
def canned():
    return CannedToolchain
