"""Target costs of the flight library for the Arm Cortex-M7 build (tools/target-report).

Modules: toolchain (the build tree and the arm-none-eabi tools), sizes (size, nm and linker
map figures), callgraph (GCC's -fcallgraph-info=su graphs and the step() functions in them),
disasm (stack bounds of precompiled code from its disassembly), pil (the QEMU run and its
semihosting log), report (the sections, the budgets and the command line).

Each parser takes the text a tool printed, so that the tests feed it canned output.
"""
