"""Stack bounds of precompiled code from canned objdump -d output."""

import pytest
from conftest import fixture_text
from target_report import disasm


@pytest.mark.parametrize("regs, expected", [
    ("r4, lr", 8), ("r3-r7, lr", 5 * 4 + 4), ("d8-d10", 3 * 8), ("d8", 8), ("s16, s17", 8),
    ("r4, r5, r6, r7, r8, r9, sl, fp, lr", 9 * 4)])
def test_register_lists(regs, expected):
    assert disasm.reglist_bytes(regs) == expected


@pytest.mark.parametrize("ins, expected", [
    ("\tpush\t{r4, r5, lr}", (12, False)),
    ("\tpush.w\t{r4, r5, r6, r7, r8, lr}", (24, False)),
    ("\tstmdb\tsp!, {r4, r5, r6, r7, r8, r9, sl, fp, lr}", (36, False)),
    ("\tvpush\t{d8-d9}", (16, False)),
    ("\tstrd\tr4, r5, [sp, #-16]!", (16, False)),
    ("\tstr.w\tlr, [sp, #-4]!", (4, False)),
    ("\tsub\tsp, #20", (20, False)),
    ("\tsubw\tsp, sp, #600\t@ 0x258", (600, False)),
    ("\tsub.w\tsp, sp, #1024", (1024, False)),
    ("\tsub\tsp, r3", (0, True)),
    ("\tadd\tsp, #20", (0, False)),
    ("\tstr\tr3, [sp, #4]", (0, False))])
def test_frame_of_one_instruction(ins, expected):
    assert disasm.frame_bytes([ins]) == expected


def image():
    return disasm.ImageStack(disasm.parse_disassembly(fixture_text("acs_pil.elf.objdump.txt")))


def test_functions_of_the_disassembly():
    funcs = disasm.parse_disassembly(fixture_text("acs_pil.elf.objdump.txt"))
    assert sorted(funcs) == sorted(["atan2", "remainder", "sin", "__ieee754_atan2",
                                    "__ieee754_rem_pio2", "__ieee754_remainder", "atan",
                                    "__kernel_rem_pio2"])
    assert len(funcs["remainder"]) == 6


def test_worst_case_through_calls_and_tail_calls():
    stack = image()
    # atan2 tail-calls __ieee754_atan2 (12 + 20) which calls atan (24 + 24)
    assert stack.worst("atan2") == (32 + 48, ["atan2 0, tail call", "__ieee754_atan2 32", "atan 48"])
    # remainder (8 + 16) calls __ieee754_remainder (8 + 32)
    assert stack.worst("remainder") == (24 + 40, ["remainder 24", "__ieee754_remainder 40"])
    # sin (8 + 24) > __ieee754_rem_pio2 (16 + 16) > __kernel_rem_pio2 (36 + 8 + 600); the
    # branch to sin+0x1c stays inside sin
    assert stack.worst("sin")[0] == 32 + 32 + 644
    assert stack.notes == set()


def test_excluded_function_costs_nothing():
    funcs = disasm.parse_disassembly(fixture_text("acs_pil.elf.objdump.txt"))
    stack = disasm.ImageStack(funcs, exclude={"__kernel_rem_pio2"})
    assert stack.worst("sin") == (32 + 32, ["sin 32", "__ieee754_rem_pio2 32"])


def test_what_the_bound_does_not_cover_is_noted():
    text = ("00000100 <f>:\n 100:\tpush\t{r4, lr}\n 102:\tblx\tr3\n 104:\tbl\t200 <g>\n"
            " 108:\tbl\t300 <missing>\n"
            "00000200 <g>:\n 200:\tsub\tsp, r2\n 202:\tbl\t100 <f>\n")
    stack = disasm.ImageStack(disasm.parse_disassembly(text))
    depth, _ = stack.worst("f")
    assert depth == 8  # g's frame is dynamic (0 counted), its call back to f is recursion
    assert stack.notes == {"f: indirect call not followed", "g: dynamic stack adjustment",
                           "f: recursion, bound is not valid",
                           "missing: not in the image, counted as 0"}


def test_leaf_cost_for_the_call_graph():
    assert image().leaf_cost("remainder") == (64, "remainder 24 > __ieee754_remainder 40")
