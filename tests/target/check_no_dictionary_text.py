#!/usr/bin/python3
"""Fails when an object or archive carries a string of the operations dictionary.

Usage: check_no_dictionary_text.py [--canary] DECLARATION FILE...

DECLARATION is acs/dictionary_table.hpp: every string literal in it (names, meanings, units,
enumeration names; adjacent literals joined as the compiler joins them) is looked for in the
loaded, non-executable sections of each FILE (an ELF object or an ar archive of them): in a
string section as a whole string or the tail of one (the linker's tail merging), elsewhere as
bytes. Exit 0: none found; 1: some found (listed); 2: bad input, or nothing to look in.
--canary turns the check round, for FILEs that hold the ground's tables: exit 0 only when
every string is found, 1 naming those that are not (the check would miss them).
"""
import re
import struct
import sys

SHF_ALLOC = 0x2
SHF_EXECINSTR = 0x4
SHF_STRINGS = 0x20
SHT_PROGBITS = 1
MIN_BYTES_OUTSIDE_STRING_SECTIONS = 4  # shorter ones match numeric data by chance

LITERAL = re.compile(r'"((?:[^"\\\n]|\\.)*)"|//[^\n]*')
BETWEEN_JOINED = re.compile(r"^[\s\\]*$")


def unescape(body):
    return body.encode("utf-8").decode("unicode_escape").encode("latin-1")


def declared_strings(text):
    """Every string literal of a C++ source, adjacent ones joined; comments skipped."""
    strings = []
    last_end = None
    for m in LITERAL.finditer(text):
        if m.group(1) is None:
            last_end = None
            continue
        value = unescape(m.group(1))
        if last_end is not None and BETWEEN_JOINED.match(text[last_end:m.start()]):
            strings[-1] += value
        else:
            strings.append(value)
        last_end = m.end()
    return sorted({s for s in strings if s})


def elf_sections(data):
    """[(name, flags, bytes)] of the loaded, non-executable PROGBITS sections of an ELF."""
    if data[:4] != b"\x7fELF":
        raise ValueError("not an ELF object")
    is64 = data[4] == 2
    endian = "<" if data[5] == 1 else ">"
    if is64:
        shoff, = struct.unpack_from(endian + "Q", data, 0x28)
        shentsize, shnum, shstrndx = struct.unpack_from(endian + "HHH", data, 0x3A)
        header = endian + "IIQQQQ"
    else:
        shoff, = struct.unpack_from(endian + "I", data, 0x20)
        shentsize, shnum, shstrndx = struct.unpack_from(endian + "HHH", data, 0x2E)
        header = endian + "IIIIII"
    rows = [struct.unpack_from(header, data, shoff + i * shentsize) for i in range(shnum)]
    names_at = rows[shstrndx][4]
    out = []
    for name_off, sh_type, flags, _addr, offset, size in rows:
        if sh_type != SHT_PROGBITS or not flags & SHF_ALLOC or flags & SHF_EXECINSTR:
            continue
        end = data.index(b"\0", names_at + name_off)
        out.append((data[names_at + name_off:end].decode(), flags, data[offset:offset + size]))
    return out


def members(data, path):
    """[(name, bytes)] of an ar archive, or the file itself when it is an object."""
    if not data.startswith(b"!<arch>\n"):
        return [(path, data)]
    out = []
    pos = 8
    while pos + 60 <= len(data):
        name = data[pos:pos + 16].decode().strip()
        size = int(data[pos + 48:pos + 58].decode().strip())
        body = data[pos + 60:pos + 60 + size]
        if name not in ("/", "//", "/SYM64/") and body[:4] == b"\x7fELF":
            out.append((name.rstrip("/"), body))
        pos += 60 + size + (size & 1)
    return out


def found_in(section_flags, section, strings):
    if section_flags & SHF_STRINGS:
        pieces = section.split(b"\0")
        return [s for s in strings if any(p.endswith(s) for p in pieces)]
    return [s for s in strings if len(s) >= MIN_BYTES_OUTSIDE_STRING_SECTIONS and s in section]


def main(argv):
    canary = len(argv) > 1 and argv[1] == "--canary"
    if canary:
        argv = argv[:1] + argv[2:]
    if len(argv) < 3:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    try:
        with open(argv[1], encoding="utf-8") as f:
            strings = declared_strings(f.read())
    except OSError as e:
        print(f"cannot read the declaration: {e}", file=sys.stderr)
        return 2
    if len(strings) < 100:
        print(f"{argv[1]}: only {len(strings)} strings read: not the dictionary's declaration",
              file=sys.stderr)
        return 2
    leaks = []
    sections_read = 0
    for path in argv[2:]:
        try:
            with open(path, "rb") as f:
                data = f.read()
            for member, body in members(data, path):
                for name, flags, section in elf_sections(body):
                    sections_read += 1
                    leaks += [(member, name, s) for s in found_in(flags, section, strings)]
        except (OSError, ValueError, struct.error) as e:
            print(f"{path}: cannot read it as an object or archive: {e}", file=sys.stderr)
            return 2
    if sections_read == 0:
        print("no data section read: nothing was checked", file=sys.stderr)
        return 2
    if canary:
        missed = sorted(set(strings) - {s for _member, _name, s in leaks})
        for s in missed:
            print(f"not found: \"{s.decode('utf-8', 'replace')}\"")
        print(f"{len(strings)} dictionary strings, {sections_read} data sections: "
              f"{len(missed)} not found")
        return 1 if missed else 0
    for member, name, s in leaks:
        print(f"{member} {name}: \"{s.decode('utf-8', 'replace')}\"")
    print(f"{len(strings)} dictionary strings, {sections_read} data sections: "
          f"{len(leaks)} found")
    return 1 if leaks else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
