"""The report end to end on a build tree of canned toolchain output: its figures, the budgets
and the exit status of the command line."""

import pytest
from conftest import CannedToolchain, fixture_text, make_tree
from target_report import exit_codes, report
from target_report.toolchain import BuildTree

CSM_ACTUATE_FRAME = "[with Vehicle = acs::CsmVehicle]\\n/src/fsw/src/component.cpp:170:6\\n300 bytes"


def csm_actuate_frame(nbytes):
    """component.cpp.ci with the CSM actuate() frame set to NBYTES (300 in the fixture)."""
    text = fixture_text("component.cpp.ci")
    assert CSM_ACTUATE_FRAME in text
    return {"component.cpp.ci": text.replace(CSM_ACTUATE_FRAME,
                                             CSM_ACTUATE_FRAME.replace("300", str(nbytes)))}


def static_report(tree_dir, capsys, overrides=None):
    tree = BuildTree(tree_dir)
    over = report.static_sections(tree, CannedToolchain(tree, overrides))
    return over, capsys.readouterr().out


def step_block(out, vehicle):
    """The lines of section 3 about one step() (from its name to the next blank line)."""
    start = out.index(f"\n  acs::Component<acs::{vehicle}>::step(")
    return out[start + 1:].split("\n\n")[0]


def test_sizes_and_sizeof(tree_dir, capsys):
    over, out = static_report(tree_dir, capsys)
    assert not over
    assert "  .text total    2600 B (2.54 KiB)        budget 32 KiB: ok" in out  # 2068 + 532
    assert "  static data    0 B (0.00 KiB)           budget 0 B:    ok" in out
    assert "  component.cpp             2068       0       0   2012 + 48 + 8" in out
    assert ("kept in a linked image (acs_pil.elf, --gc-sections): text 296 B (code 272 + rodata"
            " 16 + unwind 8), data 0, bss 4") in out  # 0xd0 + 0x40 + 0x10 + 0x8, bss 0x4
    assert "sizeof(acs::AttitudeControlComponent) = 896 B, alignof = 16" in out
    assert "sizeof(acs::StepOut) = 208 B" in out


def test_every_step_function_is_reported(tree_dir, capsys):
    _, out = static_report(tree_dir, capsys)
    assert "for each step() of acs_fsw (2 found)" in out
    ideal = step_block(out, "IdealVehicle")
    # library frames: step 48 > actuate.part.0 200 > update 400
    assert "deepest path: 648 B" in ideal
    # with libm: update 400 + atan2 80 (tail call to __ieee754_atan2 32 > atan 48)
    assert "with the C library's frames, deepest path: 728 B" in ideal
    assert "step() stack bound: 728 B   budget 1 KiB: ok" in ideal
    assert "__kernel_rem_pio2" not in ideal
    assert "code: step() itself 776 B, its call tree in acs_fsw 2076 B" in ideal  # +324+528+448
    csm = step_block(out, "CsmVehicle")
    assert "deepest path: 464 B" in csm  # step 64 > update 400
    # step 64 > actuate 300 > sin 708 (32 > rem_pio2 32 > __kernel_rem_pio2 644), a path
    # never taken; without it: step 64 > update 400 > atan2 80
    assert "with the C library's frames, deepest path: 1072 B" in csm
    assert "Without it, deepest path: 544 B" in csm
    assert "step() stack bound: 544 B   budget 1 KiB: ok" in csm
    assert "code: step() itself 256 B, its call tree in acs_fsw 832 B" in csm  # +128+448


def test_stack_over_budget(tmp_path, capsys):
    # CSM actuate 900: step 64 + actuate 900 + sin without the large reduction 64 = 1028
    over, out = static_report(make_tree(tmp_path, csm_actuate_frame(900)), capsys)
    assert over
    assert "step() stack bound: 1028 B   budget 1 KiB: OVER BUDGET" in step_block(out, "CsmVehicle")
    assert "step() stack bound: 728 B   budget 1 KiB: ok" in step_block(out, "IdealVehicle")


def test_stack_at_the_budget_passes(tmp_path, capsys):
    over, out = static_report(make_tree(tmp_path, csm_actuate_frame(896)), capsys)  # 64+896+64
    assert not over
    assert "step() stack bound: 1024 B   budget 1 KiB: ok" in out


def test_static_data_over_budget(tree_dir, capsys):
    berkeley = fixture_text("controller.cpp.obj.size-B.txt").replace(
        "      0\t      0\t    532", "      4\t      0\t    536")
    over, out = static_report(tree_dir, capsys, {"controller.cpp.obj.size-B.txt": berkeley})
    assert over
    assert "static data    4 B (0.00 KiB)           budget 0 B:    OVER BUDGET" in out


def test_text_over_budget(tree_dir, capsys):
    berkeley = fixture_text("component.cpp.obj.size-B.txt").replace("   2068\t", "  32237\t")
    over, out = static_report(tree_dir, capsys, {"component.cpp.obj.size-B.txt": berkeley})
    assert over  # 32237 + 532 = 32769 = 32 KiB + 1
    assert ".text total    32769 B (32.00 KiB)      budget 32 KiB: OVER BUDGET" in out


def run_main(tree_dir, *flags, overrides=None):
    return report.main(["--no-build", "--no-run", "--build-dir", str(tree_dir), *flags],
                       make_toolchain=lambda tree: CannedToolchain(tree, overrides))


def test_exit_status(tmp_path, capsys):
    ok = make_tree(tmp_path / "ok")
    over = make_tree(tmp_path / "over", csm_actuate_frame(900))
    assert run_main(ok, "--check") == exit_codes.OK
    assert run_main(over) == exit_codes.OK  # reported, not judged
    assert run_main(over, "--check") == exit_codes.FAILURE
    assert "target-report: a budget is exceeded" in capsys.readouterr().out


def test_no_step_function_is_a_usage_error(tree_dir, capsys):
    nm = "".join(line for line in fixture_text("nm-fsw.txt").splitlines(True)
                 if "4stepE" not in line)
    with pytest.raises(SystemExit) as e:
        run_main(tree_dir, overrides={"nm-fsw.txt": nm})
    assert e.value.code == exit_codes.USAGE
    assert "no step() of acs::AttitudeControlComponent or acs::Component<...>" in \
        capsys.readouterr().err


def test_step_function_missing_from_the_call_graphs(tmp_path, capsys):
    ci = "".join(line for line in fixture_text("component.cpp.ci").splitlines(True)
                 if "CsmVehicleEE4step" not in line)
    with pytest.raises(SystemExit) as e:
        run_main(make_tree(tmp_path, {"component.cpp.ci": ci}))
    assert e.value.code == exit_codes.USAGE
    assert ("acs::Component<acs::CsmVehicle>::step(acs::ImuSample const*, acs::TargetIn const*)"
            " not found in the call graphs") in capsys.readouterr().err


@pytest.mark.parametrize("cache, message", [
    (None, "is not configured (cmake --preset cortex-m7)"),
    ("CMAKE_CXX_COMPILER:FILEPATH=/usr/bin/c++\n", "is not a Cortex-M7 (arm-none-eabi) build")])
def test_unusable_build_tree(tmp_path, capsys, cache, message):
    if cache:
        (tmp_path / "CMakeCache.txt").write_text(cache)
    with pytest.raises(SystemExit) as e:
        run_main(tmp_path)
    assert e.value.code == exit_codes.USAGE
    assert message in capsys.readouterr().err


def test_unknown_flag(capsys):
    with pytest.raises(SystemExit) as e:
        report.main(["--bogus"])
    assert e.value.code == exit_codes.USAGE


def test_exit_codes_come_from_the_one_header():
    assert (exit_codes.OK, exit_codes.FAILURE, exit_codes.USAGE) == (0, 1, 2)


def run_library(library, *flags, overrides=None):
    return report.main(["--library", str(library), *flags],
                       make_toolchain=lambda tree: CannedToolchain(tree, overrides))


def test_library_sizes(tmp_path, capsys):
    library = tmp_path / "libacs_fsw.a"
    library.write_bytes(b"")
    assert run_library(library, "--check") == exit_codes.OK
    out = capsys.readouterr().out
    assert "  component.cpp             3016       0       0   2960 + 56 + 0" in out  # 560 + 2400
    assert "  so3.cpp                   2192       0       0   2176 + 0 + 16" in out
    assert "  .text total    5208 B (5.09 KiB)        budget 32 KiB: ok" in out  # 3016 + 2192


def test_library_with_static_data_fails_the_check(tmp_path, capsys):
    library = tmp_path / "libacs_fsw.a"
    library.write_bytes(b"")
    berkeley = fixture_text("libacs_fsw.a.size-B.txt").replace(
        "   2192\t      0\t      0\t", "   2192\t      8\t      4\t")
    overrides = {"libacs_fsw.a.size-B.txt": berkeley}
    assert run_library(library, overrides=overrides) == exit_codes.OK
    assert run_library(library, "--check", overrides=overrides) == exit_codes.FAILURE
    assert "static data    12 B (0.01 KiB)          budget 0 B:    OVER BUDGET" in \
        capsys.readouterr().out


def test_library_that_is_not_there(tmp_path, capsys):
    with pytest.raises(SystemExit) as e:
        run_library(tmp_path / "none.a")
    assert e.value.code == exit_codes.USAGE
    assert "--library: no such file" in capsys.readouterr().err
