"""The report's sections, the budgets, and the command line of tools/target-report."""

import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from . import callgraph, disasm, exit_codes, pil, sizes
from .toolchain import DEFAULT_BUILD, Toolchain, UsageError, configure_and_build, die

# The flight library's budgets on the target (tools/README.md, "target-report").
TEXT_BUDGET = 32 * 1024  # [B] .text of acs_fsw, every object
DATA_BUDGET = 0  # [B] .data + .bss of acs_fsw: every flight object is the caller's
STACK_BUDGET = 1024  # [B] one step() call tree, the C library's frames included

# newlib's sin/cos argument reduction, entered only for |x| >= 2^20*pi/2 (1.6e6 rad).
LARGE_ARGUMENT_REDUCTION = "__kernel_rem_pio2"


def kib(n):
    return f"{n} B ({n / 1024:.2f} KiB)"


def verdict(value, budget):
    return "ok" if value <= budget else "OVER BUDGET"


def budget_text(budget):
    return f"{budget // 1024} KiB" if budget >= 1024 else f"{budget} B"


def show_path(path):
    for pretty, cost, how in path:
        print(f"    {cost:>5}  {pretty}" + ("" if how == "gcc" else f"  [{how}]"))


def size_section(tree, tools, objects):
    """Section 1 from the build tree; True when over budget."""
    rows = [sizes.object_size(o.name.replace(".obj", ""), tools.size_berkeley(o),
                              tools.size_sysv(o)) for o in objects]
    print("\n1. Size of acs_fsw (arm-none-eabi-size, every object of the library)")
    over = print_sizes(rows)
    map_file = Path(str(tree.image()) + ".map")
    linked = sizes.linked_sizes(map_file.read_text()) if map_file.exists() else None
    if linked:
        kept = linked["code"] + linked["rodata"] + linked["unwind"]
        print(f"  kept in a linked image (acs_pil.elf, --gc-sections): text {kept} B "
              f"(code {linked['code']} + rodata {linked['rodata']} + unwind {linked['unwind']}),"
              f" data {linked['data']}, bss {linked['bss']}")
    return over


def print_sizes(rows):
    """The size table of ROWS, their total and its verdicts; True when over budget."""
    print(f"  {'object':<22}{'text':>8}{'data':>8}{'bss':>8}   text = code + rodata + unwind")
    total = sizes.totals(rows)
    for r in rows + [total]:
        print(f"  {r.name:<22}{r.text:>8}{r.data:>8}{r.bss:>8}   {r.split['code']} + "
              f"{r.split['rodata']} + {r.split['unwind']}")
    static_data = total.data + total.bss
    print(f"  .text total    {kib(total.text):<24} budget {budget_text(TEXT_BUDGET)}: "
          f"{verdict(total.text, TEXT_BUDGET)}")
    print(f"  static data    {kib(static_data):<24} budget {budget_text(DATA_BUDGET)}:    "
          f"{verdict(static_data, DATA_BUDGET)}  (.data {total.data} + .bss {total.bss})")
    return total.text > TEXT_BUDGET or static_data > DATA_BUDGET


def library_report(library, tools):
    """--library: the size table of an installed or stand-alone libacs_fsw.a, judged by the
    same budgets; True when over."""
    if not Path(library).is_file():
        raise UsageError(f"--library: no such file {library}")
    print(f"ACS FSW library size: {library}")
    print(f"  compiler   {tools.compiler_version()}")
    rows = sizes.archive_sizes(tools.size_berkeley(library), tools.size_sysv(library))
    if not rows:
        raise UsageError(f"--library: {library} has no object (not an archive of acs_fsw?)")
    return print_sizes(rows)


def sizeof_section(probe_symbols):
    s = sizes.sizeofs(probe_symbols)
    print("\n2. Object sizes on the target (compiled probe, nm -S)")
    print(f"  sizeof(acs::AttitudeControlComponent) = {s.get('acs_sizeof_AttitudeControlComponent')}"
          f" B, alignof = {s.get('acs_alignof_AttitudeControlComponent')}")
    print(f"  sizeof(acs::StepOut) = {s.get('acs_sizeof_StepOut')} B (step()'s return value,"
          " in the caller's frame)")
    print(f"  sizeof(acs::CsmDapComponent) = {s.get('acs_sizeof_CsmDapComponent')} B, "
          f"its StepOut {s.get('acs_sizeof_CsmStepOut')} B")


def find_steps(tools, symbols, nodes):
    """[(symbol, demangled, call-graph title)] of the step() functions acs_fsw defines."""
    code = sorted({s.name for s in symbols if sizes.is_code(s)})
    steps = callgraph.step_functions(code, tools.demangle(code))
    if not steps:
        raise UsageError("no step() of acs::AttitudeControlComponent or acs::Component<...> "
                         "among the functions of acs_fsw")
    found = []
    for sym, name in steps:
        title = callgraph.compiled_node(nodes, sym)
        if title is None:
            raise UsageError(f"{name} not found in the call graphs")
        found.append((sym, name, title))
    return found


def stack_bound(nodes, step, funcs):
    """(bytes, path, note lines) of one step() tree with the C library's frames; the large
    argument reduction of sin/cos is left out when it is on the deepest path (see below)."""
    lib = disasm.ImageStack(funcs)
    full_depth, full_path, _ = callgraph.deepest(nodes, step, lib.leaf_cost)
    print(f"  with the C library's frames, deepest path: {full_depth} B")
    show_path(full_path)
    for note in sorted(lib.notes):
        print(f"  note: {note}")
    if LARGE_ARGUMENT_REDUCTION not in full_path[-1][2]:
        return full_depth
    # Every angle the flight code hands to sin/cos is bounded (|x| <= pi), far below the
    # threshold of the reduction, so the path through it is never taken.
    feasible = disasm.ImageStack(funcs, exclude={LARGE_ARGUMENT_REDUCTION})
    depth, path, _ = callgraph.deepest(nodes, step, feasible.leaf_cost)
    callers = callgraph.callers_of(nodes, step, {"sin", "cos"})
    print(f"  The deepest path above runs through {LARGE_ARGUMENT_REDUCTION}, newlib's sin/cos "
          "argument")
    print("  reduction, entered only for |x| >= 2^20*pi/2 (1.6e6 rad). In the step() tree")
    print(f"  sin/cos are called from: {'; '.join(callers)}")
    print("  with rotation angles (a few pi at most), so that path is never taken.")
    print(f"  Without it, deepest path: {depth} B")
    show_path(path)
    return depth


def step_section(nodes, step, symbol, name, funcs, code_table):
    """Stack and code of one step() call tree; True when its stack is over budget."""
    print(f"\n  {name}")
    gcc_depth, gcc_path, problems = callgraph.deepest(nodes, step, lambda sym: (0, "external"))
    print(f"  acs_fsw frames (GCC -fcallgraph-info=su), deepest path: {gcc_depth} B")
    show_path([p for p in gcc_path if p[2] == "gcc"])
    for p in sorted(problems):
        print(f"  WARNING: {p}")
    externals = callgraph.externals_of(nodes, step)
    print(f"  precompiled callees (newlib, no GCC stack data): {', '.join(externals)}")
    print("  their worst-case stack, bounded from the disassembly of acs_pil.elf:")
    lib = disasm.ImageStack(funcs)
    for sym in externals:
        depth, path = lib.worst(sym)
        print(f"    {depth:>5}  {sym:<10} {' > '.join(path)}")
    bound = stack_bound(nodes, step, funcs)
    print(f"  step() stack bound: {bound} B   budget {budget_text(STACK_BUDGET)}: "
          f"{verdict(bound, STACK_BUDGET)}")
    own = code_table.get((None, symbol), code_table.get((callgraph.object_of(step), symbol), 0))
    tree_bytes, missing = callgraph.tree_code_bytes(nodes, step, code_table)
    print(f"  code: step() itself {own} B, its call tree in acs_fsw {tree_bytes} B "
          f"(nm -S{'; not found: ' + ', '.join(missing) if missing else ''})")
    return bound > STACK_BUDGET or bool(problems)


def stack_section(tools, objects, image):
    """Section 3, for every step() of acs_fsw; True when one is over budget."""
    nodes = callgraph.load_callgraph(ci.read_text() for ci in objects["ci"])
    symbols = sizes.parse_nm(tools.nm_sizes(objects["obj"]))
    steps = find_steps(tools, symbols, nodes)
    funcs = disasm.parse_disassembly(tools.disassemble(image))
    code_table = sizes.code_table(symbols)
    print(f"\n3. Worst-case stack and code of one step() call tree, for each step() of acs_fsw "
          f"({len(steps)} found)")
    over = False
    for sym, name, title in steps:
        over |= step_section(nodes, title, sym, name, funcs, code_table)
    return over


def pil_section(image):
    """Section 4; True when the run failed or step()'s measured stack is over budget."""
    run = pil.run_image(image)
    print("\n4. PIL image on QEMU mps2-an500 (acs_pil.elf, closed loops: the ideal vehicle 1001 "
          "steps, the csm 3001 periods)")
    if run is None:
        print("  qemu-system-arm not found: not run")
        return False
    if run.error:
        print(f"  {run.error}")
        return pil_failed(run)
    print(f"  exit status {run.rc}, QEMU wall time {run.seconds:.2f} s")
    for vehicle, stack in run.stacks.items():
        print(f"  step() stack measured, {vehicle} (painted stack, max over all steps): {stack} B"
              f"   budget {budget_text(STACK_BUDGET)}: {verdict(stack, STACK_BUDGET)}")
    for key in ("sizeof", "final", "torque", "csm"):
        if key in run.figures:
            print(f"  {run.figures[key]}")
    return pil_failed(run)


def pil_failed(run):
    """The closed-loop image failed, printed no stack figure, or step() used over budget."""
    return bool(run.error) or run.rc != 0 or run.stack is None or run.stack > STACK_BUDGET


def compare_section(tree, tools):
    """Section 5: the PIL comparison with the host, figures from acs-pil-record compare.
    True only when the comparison ran and failed (not built or not run: False)."""
    print("\n5. PIL comparison with the host (acs_pil_compare.elf on QEMU, acs-pil-record compare)")
    image = tree.image("acs_pil_compare")
    tool_path = tree.host_tool()
    if not tree.compare_configured() or not image.exists():
        print(f"  not built: the host tool {tool_path} was missing when {tree.path} was configured")
        print("  (build the host preset, then cmake --preset cortex-m7; or run tools/pil-compare)")
        return False
    if not tool_path.exists():
        print(f"  the host tool {tool_path} is missing: build the host preset")
        return False
    run = pil.run_image(image)
    if run is None:
        print("  qemu-system-arm not found: not run")
        return False
    if run.error:
        print(f"  {run.error}")
        return True
    steps = sum(1 for line in run.lines if line.startswith(("OL ", "CLT ", "CSM ")))
    print(f"  exit status {run.rc}, QEMU wall time {run.seconds:.2f} s "
          f"({steps} steps printed, {len(run.text) / 1e6:.1f} MB of console output)")
    for line in run.lines:
        if line.startswith("TABLE"):
            print(f"  {line}")
    text, data, bss = sizes.parse_berkeley(tools.size_berkeley(image))
    print(f"  image: {text + data} B in the 4 MiB code region (the table of recorded inputs is "
          f"read-only data there), {data + bss} B of RAM before the stack")
    with tempfile.NamedTemporaryFile("w", suffix=".log", delete=False) as log:
        log.write(run.text)
    try:
        p = subprocess.run([str(tool_path), "compare", log.name], text=True, capture_output=True)
    finally:
        os.unlink(log.name)
    print_comparison(p.stdout)
    return p.returncode != 0 or run.rc != 0


def print_comparison(text):
    figures = pil.compare_figures(text)
    ol = figures.get("PIL-OL-SUMMARY", [""])[0]
    cl = figures.get("PIL-CL-SUMMARY", [""])[0]
    f = pil.field_of
    loc = pil.field_note(ol, "max_ulps")
    print("  open loop: the six study trials x {euler, manifold}, every recorded state and target"
          " replayed on the target")
    print(f"    torques bit-identical: {f(ol, 'bit_identical_torques')} of {f(ol, 'torques')} "
          f"(components: {f(ol, 'bit_identical_components')} of {f(ol, 'components')})")
    print(f"    largest difference: {f(ol, 'max_ulps')} ulps of the component itself ({loc}); "
          f"{f(ol, 'max_diff_in_peak_ulps')} ulps of the run's peak torque = "
          f"{f(ol, 'max_diff_over_peak')} of the peak (tolerance 1e-12 of the peak)")
    for line in figures.get("PIL-OL-ULPS", []):
        print(f"    {line.replace('components_by_ulps', 'components by ulps')}")
    print("  closed loop on the target: plant and component, the six manifold trials, 1001 steps each")
    print(f"    largest attitude difference from the host: {f(cl, 'max_attitude_diff_rad')} rad"
          f" ({pil.field_note(cl, 'max_attitude_diff_rad')}; tolerance 1e-9 rad); "
          f"bit-identical states: {f(cl, 'bit_identical_states')} of {f(cl, 'steps')}")
    csm = figures.get("PIL-CSM-SUMMARY", [""])[0]
    print("  csm: the six CSM trials x {euler, manifold, gimbal}, every recorded IMU sample replayed on the"
          " target")
    print(f"    periods with the host's jet on-times to the tick: {f(csm, 'identical_periods')} of "
          f"{f(csm, 'periods')} ({f(csm, 'periods_firing')} firing); largest difference "
          f"{f(csm, 'max_tick_difference')} ticks (tolerance 0)")
    for line in text.splitlines():
        if line.startswith("PIL-PROBLEM"):
            print(f"  {line}")
    print(f"  comparison: {figures.get('PIL-COMPARE', ['FAIL (no verdict)'])[0]}")


def image_section(tree, tools):
    """Section 6: the flight image acs-fsw-m7 (the component behind the serial link): its
    sizes, what of the link codec it kept, and the stack of its main loop over one step."""
    image = tree.image("acs-fsw-m7")
    print("\n6. The flight image acs-fsw-m7 (both components, the link codec, the UART loop)")
    if not image.exists():
        print(f"  {image} not built")
        return False
    text, data, bss = sizes.parse_berkeley(tools.size_berkeley(image))
    print(f"  .text {text} B, .data {data} B, .bss {bss} B (arm-none-eabi-size)")
    linked = sizes.linked_sizes(Path(f"{image}.map").read_text(), archive="libacs_link.a")
    if linked is not None:
        print(f"  of it the link codec (libacs_link.a, from the linker map): "
              f"{', '.join(f'{cls} {n} B' for cls, n in linked.items() if n)}")
    nodes = callgraph.load_callgraph(ci.read_text() for ci in tree.image_call_graphs())
    root = callgraph.compiled_node(nodes, "acs_image_main")
    if root is None:
        raise UsageError("acs_image_main not found in the call graphs of acs-fsw-m7")
    print("  stack of the main loop, a request received to its answer sent (a step of either "
          "vehicle on the deepest path), GCC frames and the C library's from the disassembly:")
    funcs = disasm.parse_disassembly(tools.disassemble(image))
    bound = stack_bound(nodes, root, funcs)
    print(f"  main loop stack bound: {bound} B")
    return False


def header(tree, tools):
    print("ACS FSW target report: Arm Cortex-M7 (-mcpu=cortex-m7 -mfpu=fpv5-d16 "
          "-mfloat-abi=hard -mthumb)")
    print(f"  compiler   {tools.compiler_version()}")
    print(f"  build      {tree.path} ({tree.value('CMAKE_BUILD_TYPE') or '?'})")


def static_sections(tree, tools):
    """Sections 1-3, read from the build tree; True when a budget is exceeded."""
    image = tree.image()
    if not image.exists():
        raise UsageError(f"{image} not built")
    objects = {"obj": tree.fsw_objects(), "ci": tree.call_graphs()}
    probe = tree.sizeof_probe()
    header(tree, tools)
    over = size_section(tree, tools, objects["obj"])
    sizeof_section(sizes.parse_nm(tools.nm_sizes([probe]), probe.name))
    over |= stack_section(tools, objects, image)
    return over


def parse_args(argv):
    ap = argparse.ArgumentParser(
        prog="tools/target-report",
        description="Target costs of the flight library (Arm Cortex-M7): sizes, sizeof, "
                    "step() stack and code, the PIL runs on QEMU.",
        epilog=f"Budgets: .text <= {TEXT_BUDGET // 1024} KiB, .data + .bss <= {DATA_BUDGET} B, "
               f"step() stack <= {STACK_BUDGET} B. Exit status: {exit_codes.OK} ok (or over "
               f"budget without --check), {exit_codes.FAILURE} with --check when a budget is "
               f"exceeded or a PIL run failed, {exit_codes.USAGE} bad usage or an unusable "
               "build tree.")
    ap.add_argument("--build-dir", type=Path, default=DEFAULT_BUILD,
                    help="the cortex-m7 build tree (default build/cortex-m7)")
    ap.add_argument("--no-build", action="store_true", help="use the tree as it is")
    ap.add_argument("--no-run", action="store_true", help="do not run the PIL images on QEMU")
    ap.add_argument("--check", action="store_true",
                    help=f"exit {exit_codes.FAILURE} when a budget is exceeded or a PIL run failed")
    ap.add_argument("--library", type=Path, metavar="LIB",
                    help="only the size table of this libacs_fsw.a (built for the target "
                         "elsewhere, e.g. stand-alone), judged by the size budgets")
    return ap.parse_args(argv)


def main(argv=None, make_toolchain=Toolchain):
    """The command line; MAKE_TOOLCHAIN(tree) gives what runs the arm-none-eabi tools."""
    args = parse_args(argv)
    try:
        if args.library:
            over = library_report(args.library, make_toolchain(None))
        else:
            tree = configure_and_build(args.build_dir, args.no_build)
            tools = make_toolchain(tree)
            over = static_sections(tree, tools)
            if not args.no_run:
                over |= pil_section(tree.image())
                over |= compare_section(tree, tools)
            over |= image_section(tree, tools)
    except UsageError as e:
        die(str(e))
    except subprocess.CalledProcessError as e:
        print(f"target-report: {' '.join(map(str, e.cmd))} failed (exit {e.returncode}): "
              f"{(e.stderr or '').strip()}", file=sys.stderr)
        return exit_codes.FAILURE
    if over:
        print("\ntarget-report: a budget is exceeded or a run failed (above)")
    return exit_codes.FAILURE if (args.check and over) else exit_codes.OK
