"""The exit codes of every tool, read from the one place they are named (tools/cli/exit_codes.hpp)."""

import re
from pathlib import Path

HEADER = Path(__file__).resolve().parent.parent / "cli" / "exit_codes.hpp"


def _read(header):
    codes = dict(re.findall(r"constexpr int (k\w+) =\s*(\d+);", header.read_text()))
    return {name: int(value) for name, value in codes.items()}


_CODES = _read(HEADER)
OK = _CODES["kOk"]
FAILURE = _CODES["kFailure"]
USAGE = _CODES["kUsage"]
