"""The PIL images on QEMU mps2-an500: the run, and the figures of its semihosting log."""

import re
import shutil
import subprocess
import time
from dataclasses import dataclass, field

STACK = re.compile(r"^STACK step\(\) measured_max_bytes=(\d+)")


@dataclass
class PilRun:
    rc: int = 0
    seconds: float = 0.0
    text: str = ""
    error: str = ""  # set when the image did not run to its end
    stack: int = None  # [B] step()'s measured stack, when the image printed it
    figures: dict = field(default_factory=dict)  # SIZEOF / CL-FINAL lines, by key

    @property
    def lines(self):
        return self.text.splitlines()


def parse_log(text, rc=0, seconds=0.0):
    """The figures of a PIL image's console output (QEMU's semihosting log)."""
    run = PilRun(rc=rc, seconds=seconds, text=text)
    for line in run.lines:
        if m := STACK.match(line):
            run.stack = int(m.group(1))
        elif line.startswith("CL-FINAL t=20"):
            run.figures["final"] = line
        elif line.startswith("CL-FINAL torque"):
            run.figures["torque"] = line
        elif line.startswith("SIZEOF"):
            run.figures["sizeof"] = line
    return run


def qemu_command(qemu, image):
    return [qemu, "-machine", "mps2-an500", "-nographic", "-monitor", "none", "-serial", "none",
            "-semihosting-config", "enable=on,target=native", "-kernel", str(image)]


def run_image(image, timeout=60):
    """The image's run on QEMU, or None when qemu-system-arm is not installed."""
    qemu = shutil.which("qemu-system-arm")
    if not qemu:
        return None
    t0 = time.monotonic()
    try:
        # QEMU writes the semihosting console to stderr.
        p = subprocess.run(qemu_command(qemu, image), text=True, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, timeout=timeout)
    except subprocess.TimeoutExpired:
        return PilRun(rc=-1, error=f"QEMU timed out after {timeout} s")
    return parse_log(p.stdout, p.returncode, time.monotonic() - t0)


def compare_figures(text):
    """{tag: [rest of line]} of acs-pil-record compare's output ("TAG rest")."""
    figures = {}
    for line in text.splitlines():
        tag, _, rest = line.partition(" ")
        figures.setdefault(tag, []).append(rest)
    return figures


def field_of(text, name):
    """The value of NAME=value in a summary line, or "?"."""
    m = re.search(rf"(?:^| ){name}=(\S+)", text)
    return m.group(1) if m else "?"


def field_note(text, name):
    """The parenthesis after NAME=value in a summary line (where it was found), or "?"."""
    m = re.search(rf"(?:^| ){name}=\S+ \(([^)]*)\)", text)
    return m.group(1) if m else "?"
