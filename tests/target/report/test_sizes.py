"""Sizes from canned arm-none-eabi-size, nm -S and linker-map output."""

import pytest
from conftest import fixture_text
from target_report import sizes


@pytest.mark.parametrize("section, cls", [
    (".text", "code"), (".text._ZN3acs3ExpE", "code"), (".rodata.cst8", "rodata"),
    (".ARM.exidx.text.f", "unwind"), (".ARM.extab", "unwind"), (".data.x", "data"),
    (".bss", "bss"), ("COMMON", "bss"), (".comment", None), (".ARM.attributes", None)])
def test_section_class(section, cls):
    assert sizes.section_class(section) == cls


def test_berkeley():
    assert sizes.parse_berkeley(fixture_text("component.cpp.obj.size-B.txt")) == (2068, 0, 0)


def test_sysv_split_by_class():
    split = sizes.parse_sysv(fixture_text("component.cpp.obj.size-A.txt"))
    # code: 776 + 256 + 324 + 528 + 128; .comment, .ARM.attributes and "Total" not counted
    assert split == {"code": 2012, "rodata": 48, "unwind": 8, "data": 0, "bss": 0}


def test_totals_over_objects():
    rows = [sizes.object_size(o, fixture_text(f"{o}.size-B.txt"), fixture_text(f"{o}.size-A.txt"))
            for o in ("component.cpp.obj", "controller.cpp.obj")]
    total = sizes.totals(rows)
    assert (total.text, total.data, total.bss) == (2068 + 532, 0, 0)
    assert total.split == {"code": 2012 + 448, "rodata": 48 + 84, "unwind": 8, "data": 0, "bss": 0}


def test_linked_sizes_count_the_library_after_the_memory_map_only():
    kept = sizes.linked_sizes(fixture_text("acs_pil.elf.map"))
    # code 0xd0 + 0x40 (Exp, wrap); the discarded toGimbal231 (0x188), pil_main's .text and
    # COMMON and libm's sin are not the library's or not kept.
    assert kept == {"code": 0xd0 + 0x40, "rodata": 0x10, "unwind": 0x8, "data": 0, "bss": 0x4}


def test_linked_sizes_without_a_memory_map():
    assert sizes.linked_sizes("Archive member included\n") is None


def test_nm_of_several_files():
    symbols = sizes.parse_nm(fixture_text("nm-fsw.txt"))
    assert len(symbols) == 7
    step = [s for s in symbols if s.name.endswith("12IdealVehicleEE4stepEPKNS_7StateInEPKNS_8TargetInE")]
    assert step == [sizes.Symbol("component.cpp.obj",
                                 "_ZN3acs9ComponentINS_12IdealVehicleEE4stepEPKNS_7StateInEPKNS_8TargetInE",
                                 "W", 0x308)]
    assert {s.file for s in symbols} == {"component.cpp.obj", "controller.cpp.obj"}


def test_code_table_keys_local_functions_by_object():
    table = sizes.code_table(sizes.parse_nm(fixture_text("nm-fsw.txt")))
    part = "_ZN3acs9ComponentINS_12IdealVehicleEE7actuateENS_5InputE.part.0"
    assert table[("component.cpp.obj", part)] == 0x144
    assert (None, part) not in table
    assert table[(None, "_ZN3acs9ComponentINS_10CsmVehicleEE7actuateENS_5InputE")] == 0x80
    assert all(name != "_ZN3acsL7kLimitsE" for _, name in table)  # read-only data, not code
    assert len(table) == 6


def test_sizeofs_of_the_probe():
    s = sizes.sizeofs(sizes.parse_nm(fixture_text("nm-probe.txt"), "sizeof_probe.cpp.obj"))
    assert s == {"acs_sizeof_AttitudeControlComponent": 0x380, "acs_sizeof_StepOut": 0xd0,
                 "acs_alignof_AttitudeControlComponent": 0x10}
