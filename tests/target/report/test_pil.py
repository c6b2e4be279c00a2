"""The figures of a PIL image's QEMU semihosting log, and its verdict."""

from conftest import fixture_text
from target_report import pil, report


def test_figures_of_the_log():
    run = pil.parse_log(fixture_text("acs_pil.log"), rc=0, seconds=0.2)
    assert run.stack == 968
    assert run.figures["final"].startswith("CL-FINAL t=20 error_deg=0.000349280")
    assert run.figures["torque"].startswith("CL-FINAL torque_Nm=")
    assert run.figures["sizeof"].startswith("SIZEOF AttitudeControlComponent=896")


def test_verdict_of_a_run():
    log = fixture_text("acs_pil.log")
    assert not report.pil_failed(pil.parse_log(log))
    budget = report.STACK_BUDGET
    assert not report.pil_failed(pil.parse_log(log.replace("=968 ", f"={budget} ")))
    assert report.pil_failed(pil.parse_log(log.replace("=968 ", f"={budget + 4} ")))
    assert report.pil_failed(pil.parse_log(log, rc=1))
    no_stack = "".join(line for line in log.splitlines(True) if not line.startswith("STACK"))
    assert report.pil_failed(pil.parse_log(no_stack))
    assert report.pil_failed(pil.PilRun(rc=-1, error="QEMU timed out after 60 s"))


def test_qemu_command_runs_the_image_with_semihosting():
    cmd = pil.qemu_command("qemu-system-arm", "bin/acs_pil.elf")
    assert cmd[:3] == ["qemu-system-arm", "-machine", "mps2-an500"]
    assert cmd[-2:] == ["-kernel", "bin/acs_pil.elf"]
    assert "enable=on,target=native" in cmd


def test_comparison_figures():
    text = ("PIL-OL-SUMMARY torques=12012 bit_identical_torques=5252 max_ulps=96 "
            "(trial6-manifold step 974 axis 0) max_diff_over_peak=3.2e-15\n"
            "PIL-OL-ULPS components_by_ulps 0:23251\n"
            "PIL-COMPARE PASS\n")
    figures = pil.compare_figures(text)
    assert figures["PIL-COMPARE"] == ["PASS"]
    ol = figures["PIL-OL-SUMMARY"][0]
    assert pil.field_of(ol, "torques") == "12012"
    assert pil.field_of(ol, "bit_identical_torques") == "5252"
    assert pil.field_of(ol, "steps") == "?"
    assert pil.field_note(ol, "max_ulps") == "trial6-manifold step 974 axis 0"
    assert pil.field_note(ol, "torques") == "?"
