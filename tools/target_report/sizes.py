"""Code and data sizes: arm-none-eabi-size of each object, nm -S symbol sizes, and what a
linked image kept (its linker map)."""

import re
from dataclasses import dataclass, field

CLASSES = ("code", "rodata", "unwind", "data", "bss")


def section_class(name):
    """The class an ELF section counts in, or None for sections that take no target memory."""
    if name.startswith(".text"):
        return "code"
    if name.startswith(".rodata"):
        return "rodata"
    if name.startswith((".ARM.exidx", ".ARM.extab")):
        return "unwind"
    if name.startswith(".data"):
        return "data"
    if name.startswith(".bss") or name == "COMMON":
        return "bss"
    return None


@dataclass
class ObjectSize:
    name: str
    text: int
    data: int
    bss: int
    split: dict = field(default_factory=lambda: dict.fromkeys(CLASSES, 0))


def parse_berkeley(text):
    """(text, data, bss) from `size -B FILE`: a header line, then the figures."""
    figures = text.splitlines()[1].split()
    return tuple(int(v) for v in figures[:3])


def parse_sysv(text):
    """Bytes per section class from `size -A -d FILE` (lines "name size addr")."""
    split = dict.fromkeys(CLASSES, 0)
    for line in text.splitlines():
        parts = line.split()
        if len(parts) >= 2 and parts[0].startswith(".") and parts[1].isdigit():
            cls = section_class(parts[0])
            if cls:
                split[cls] += int(parts[1])
    return split


def parse_berkeley_rows(text):
    """[(member, text, data, bss)] from `size -B ARCHIVE`: one line per member, named
    "member.obj (ex path/lib.a)"."""
    rows = []
    for line in text.splitlines()[1:]:
        parts = line.split(None, 5)
        if len(parts) == 6:
            rows.append((parts[5].split(" (ex ")[0], *(int(v) for v in parts[:3])))
    return rows


def parse_sysv_members(text):
    """{member: bytes per section class} from `size -A -d ARCHIVE`: a block per member,
    headed "member.obj   (ex path/lib.a):"."""
    blocks = re.split(r"^(\S+)\s+\(ex [^)]*\):$", text, flags=re.M)
    return {name: parse_sysv(body) for name, body in zip(blocks[1::2], blocks[2::2])}


def archive_sizes(berkeley_text, sysv_text):
    """ObjectSize of every member of an archive."""
    splits = parse_sysv_members(sysv_text)
    return [ObjectSize(name.removesuffix(".obj").removesuffix(".o"), text, data, bss,
                       splits.get(name, dict.fromkeys(CLASSES, 0)))
            for name, text, data, bss in parse_berkeley_rows(berkeley_text)]


def object_size(name, berkeley_text, sysv_text):
    text, data, bss = parse_berkeley(berkeley_text)
    return ObjectSize(name, text, data, bss, parse_sysv(sysv_text))


def totals(rows):
    """One ObjectSize named "total" summing ROWS."""
    total = ObjectSize("total", 0, 0, 0)
    for row in rows:
        total.text += row.text
        total.data += row.data
        total.bss += row.bss
        for cls in CLASSES:
            total.split[cls] += row.split[cls]
    return total


MAP_ENTRY = re.compile(r"^ (\.\S+|COMMON)\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S+)$", re.M)


def linked_sizes(map_text, archive="libacs_fsw.a"):
    """What of ARCHIVE a linked image kept after --gc-sections, by section class, from the
    GNU ld map; None when the text has no memory map."""
    start = map_text.find("Linker script and memory map")
    if start < 0:
        return None
    text = map_text[start:]
    # ld puts a long input-section name on a line of its own, the address on the next.
    joined = re.sub(r"^ (\.\S+)\n\s+(0x)", r" \1 \2", text, flags=re.M)
    kept = dict.fromkeys(CLASSES, 0)
    for m in MAP_ENTRY.finditer(joined):
        name, size, origin = m.group(1), int(m.group(3), 16), m.group(4)
        cls = section_class(name)
        if f"{archive}(" in origin and cls:
            kept[cls] += size
    return kept


@dataclass(frozen=True)
class Symbol:
    file: str
    name: str
    kind: str  # nm's letter: T/t code, W/w weak, D/d data, B/b bss, R/r read-only
    size: int


NM_LINE = re.compile(r"^[0-9a-fA-F]+ (?:([0-9a-fA-F]+) )?([A-Za-z]) (\S+)$")


def parse_nm(text, single_file=""):
    """Symbols from `nm -S --defined-only`: "addr [size] kind name" lines, each file's after
    a "file:" header when nm was given several (SINGLE_FILE names the file otherwise)."""
    symbols = []
    current = single_file
    for line in text.splitlines():
        if line.endswith(":") and " " not in line:
            current = line[:-1].rsplit("/", 1)[-1]
        elif m := NM_LINE.match(line):
            size = int(m.group(1), 16) if m.group(1) else 0
            symbols.append(Symbol(current, m.group(3), m.group(2), size))
    return symbols


def is_code(symbol):
    return symbol.kind in "TtWw"


def sizeofs(symbols):
    """sizeof/alignof figures of the compiled probe: array symbols acs_sizeof_X, acs_alignof_X."""
    return {s.name: s.size for s in symbols if s.name.startswith(("acs_sizeof_", "acs_alignof_"))}


def code_table(symbols):
    """{(file, name): size} of local functions and {(None, name): size} of global ones (a
    COMDAT function defined in several objects is kept once)."""
    table = {}
    for s in symbols:
        if is_code(s):
            table.setdefault((s.file if s.kind == "t" else None, s.name), s.size)
    return table
