"""Worst-case stack of precompiled code (newlib's libm and libc), bounded from the
disassembly of a linked image: GCC has no stack figures for code it did not compile."""

import re

FUNC = re.compile(r"^([0-9a-f]+) <([^>]+)>:$")
CALL = re.compile(r"\tbl\s+[0-9a-f]+ <([^>+]+)>")
TAIL = re.compile(
    r"\tb(?:eq|ne|cs|hs|cc|lo|mi|pl|vs|vc|hi|ls|ge|lt|gt|le|al)?(?:\.w|\.n)?\s+[0-9a-f]+ <([^>+]+)>")
INDIRECT = re.compile(r"\tblx\s+r")


def reglist_bytes(text):
    """Bytes a push/vpush register list stores: 4 per core or s register, 8 per d register."""
    total = 0
    for item in text.split(","):
        item = item.strip()
        m = re.fullmatch(r"([rds])(\d+)-[rds](\d+)", item)
        if m:
            count = int(m.group(3)) - int(m.group(2)) + 1
            kind = m.group(1)
        else:
            count = 1
            kind = item[0] if item[:1] in ("d", "s") and item[1:].isdigit() else "r"
        total += count * (8 if kind == "d" else 4)
    return total


def frame_bytes(lines):
    """(bytes, dynamic): upper bound of one function's own frame, every stack-pointer
    decrement summed; DYNAMIC when sp moves by a register (no static bound)."""
    total = 0
    dynamic = False
    for ins in lines:
        if m := re.search(r"\t(?:push(?:\.w)?|stmdb(?:\.w)?\s+sp!,)\s*\{([^}]*)\}", ins):
            total += reglist_bytes(m.group(1))
        elif m := re.search(r"\t(?:vpush|vstmdb\s+sp!,)\s*\{([^}]*)\}", ins):
            total += reglist_bytes(m.group(1))
        elif m := re.search(r"\tstrd?(?:\.w)?\s+[^\[]*\[sp, #-(\d+)\]!", ins):
            total += int(m.group(1))
        elif m := re.search(r"\tsub(?:s|w|\.w)?\s+sp, (?:sp, )?#(\d+)", ins):
            total += int(m.group(1))
        elif re.search(r"\tsub(?:s|\.w)?\s+sp, (?:sp, )?r\d", ins):
            dynamic = True
    return total, dynamic


def parse_disassembly(text):
    """{function: [instruction lines]} from `objdump -d --no-show-raw-insn`."""
    funcs = {}
    current = None
    for line in text.splitlines():
        m = FUNC.match(line)
        if m:
            current = m.group(2)
            funcs[current] = []
        elif current and line.startswith(" "):
            funcs[current].append(line)
    return funcs


class ImageStack:
    """worst(f) = max(frame(f) + worst(bl callee), worst(tail-called function)), with NOTES
    on what the bound does not cover (recursion, indirect calls, dynamic frames)."""

    def __init__(self, funcs, exclude=()):
        self.funcs = funcs
        self.exclude = set(exclude)
        self.memo = {}
        self.notes = set()

    def worst(self, name, active=()):
        """(bytes, path): path entries "name frame" along the deepest chain."""
        if name in self.memo:
            return self.memo[name]
        if name in self.exclude:
            return 0, [f"{name} (excluded)"]
        if name not in self.funcs:
            self.notes.add(f"{name}: not in the image, counted as 0")
            return 0, [f"{name} (?)"]
        if name in active:
            self.notes.add(f"{name}: recursion, bound is not valid")
            return 0, [f"{name} (recursion)"]
        lines = self.funcs[name]
        frame, dynamic = frame_bytes(lines)
        if dynamic:
            self.notes.add(f"{name}: dynamic stack adjustment")
        if any(INDIRECT.search(i) for i in lines):
            self.notes.add(f"{name}: indirect call not followed")
        best_call, best_call_path = 0, []
        best_tail, best_tail_path = 0, []
        for ins in lines:
            if m := CALL.search(ins):
                depth, path = self.worst(m.group(1), active + (name,))
                if depth > best_call:
                    best_call, best_call_path = depth, path
            elif (m := TAIL.search(ins)) and m.group(1) != name:
                depth, path = self.worst(m.group(1), active + (name,))
                if depth > best_tail:
                    best_tail, best_tail_path = depth, path
        if frame + best_call >= best_tail:
            result = (frame + best_call, [f"{name} {frame}"] + best_call_path)
        else:
            result = (best_tail, [f"{name} {frame}, tail call"] + best_tail_path)
        self.memo[name] = result
        return result

    def leaf_cost(self, symbol):
        """The cost of an external call-graph leaf for callgraph.deepest."""
        depth, path = self.worst(symbol)
        return depth, " > ".join(path)
