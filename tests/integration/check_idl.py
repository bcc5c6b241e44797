#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Checks that idl/edl.idl, the C message structs and the CAN frame catalogue say the same thing.

The IDL is the single source of truth for the bus messages; the C side (bus/bus_msg.h,
fsw/core/fsw_types.h) must mirror it field for field: every IDL message is `Header header`
followed by the fields of its C body struct, in the same order, with the same types and array
sizes; nested structs likewise; the IDL constants equal their C #defines. The DDS backend
copies samples by layout, so a drift here would corrupt data silently: this test fails first.
The CAN catalogue (bus/can_catalogue.c) lists each message's fields for its wire codec: they
must be the IDL's fields (nested structs flattened as "cmd.bank_rad"), in order, with the
same types and counts, and every IDL message must have a CAN identifier.

usage: check_idl.py SOURCE_DIR
"""
import re
import sys

# IDL struct -> (C struct, True if the IDL struct starts with `Header header` before the body)
MIRRORS = {
    "Header": ("bus_header_t", False),
    "Hello": ("bus_hello_t", True),
    "TableLoad": ("bus_table_load_t", True),
    "TableAck": ("bus_table_ack_t", True),
    "Sensors": ("fsw_sensors_t", True),
    "FswCommands": ("fsw_commands_t", False),
    "Commands": ("bus_commands_t", True),
    "FswTelemetry": ("fsw_telemetry_t", True),
    "Stop": ("bus_stop_t", True),
}
CONSTANTS = {"PROTOCOL_VERSION": "BUS_PROTOCOL_VERSION",
             "TABLE_SEGMENT_BYTES": "BUS_TABLE_SEGMENT_BYTES"}
IDL_TYPES = {"unsigned long": "uint32_t", "long long": "int64_t", "unsigned long long": "uint64_t",
             "long": "int32_t", "double": "double", "float": "float", "octet": "uint8_t",
             "boolean": "bool"}


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def parse_idl(path):
    text = strip_comments(open(path).read())
    consts = {m.group(1): int(m.group(2))
              for m in re.finditer(r"const\s+[\w ]+?\s+(\w+)\s*=\s*(\d+)\s*;", text)}
    structs = {}
    for m in re.finditer(r"struct\s+(\w+)\s*\{(.*?)\};", text, flags=re.S):
        fields = []
        for decl in filter(None, (d.strip() for d in m.group(2).split(";"))):
            f = re.fullmatch(r"([\w ]+?)\s+(\w+)\s*(?:\[\s*(\w+)\s*\])?", decl)
            if f is None:
                raise SystemExit(f"{path}: struct {m.group(1)}: cannot read '{decl}'")
            ctype = IDL_TYPES.get(f.group(1), MIRRORS.get(f.group(1), (f.group(1),))[0])
            dim = f.group(3)
            dim = None if dim is None else consts.get(dim, dim)
            fields.append((ctype, f.group(2), None if dim is None else int(dim)))
        structs[m.group(1)] = fields
    return consts, structs


def parse_c(paths):
    defines, structs = {}, {}
    for path in paths:
        text = strip_comments(open(path).read())
        for m in re.finditer(r"#define\s+(\w+)\s+\(?(\d+)u?\)?", text):
            defines[m.group(1)] = int(m.group(2))
        for m in re.finditer(r"typedef\s+struct\s*\{(.*?)\}\s*(\w+)\s*;", text, flags=re.S):
            if "{" in m.group(1):
                continue  # bus_msg_t (a tagged union): checked separately below
            fields = []
            for decl in filter(None, (d.strip() for d in m.group(1).split(";"))):
                f = re.fullmatch(r"(\w+)\s+(.+)", decl, flags=re.S)
                for name in (n.strip() for n in f.group(2).split(",")):
                    a = re.fullmatch(r"(\w+)\s*(?:\[\s*(\w+)\s*\])?", name)
                    dim = a.group(2)
                    if dim is not None:
                        dim = defines[dim] if dim in defines else int(dim.rstrip("u"))
                    fields.append((f.group(1), a.group(1), dim))
            structs[m.group(2)] = fields
    return defines, structs


CAN_TYPES = {"CAN_F_U8": "uint8_t", "CAN_F_U32": "uint32_t", "CAN_F_I64": "int64_t",
             "CAN_F_F64": "double"}


def flatten(idl, name, prefix=""):
    """IDL fields of struct `name` with nested structs expanded, as (ctype, dotted name, dim)."""
    out = []
    for ctype, fname, dim in idl[name]:
        nested = next((k for k, (c, _) in MIRRORS.items() if c == ctype and k in idl), None)
        if nested is not None and ctype != "bus_header_t":
            out += flatten(idl, nested, prefix + fname + ".")
        else:
            out.append((ctype, prefix + fname, dim or 1))
    return out


def check_can(src, idl, defines, errors):
    text = strip_comments(open(f"{src}/bus/can_catalogue.c").read())
    lists = {}
    for m in re.finditer(r"static const can_field_t (\w+)\[\] = \{(.*?)\};", text, flags=re.S):
        lists[m.group(1)] = [(CAN_TYPES[t], name, defines.get(n, None) or int(n))
                             for _, name, t, n in re.findall(
                                 r"F\((\w+),\s*([\w.]+),\s*(\w+),\s*(\w+)\)", m.group(2))]
    entries = re.findall(r'\{BUS_MSG_\w+,\s*BUS_ROLE_\w+,\s*"(\w+)",\s*0x[0-9a-fA-F]+u,\s*(\w+),',
                         text)
    if not entries:
        errors.append("can_catalogue.c: no catalogue entries found")
    for msg, fields in entries:
        if msg not in idl:
            errors.append(f"CAN catalogue has {msg}, which the IDL does not define")
            continue
        want = [f for f in flatten(idl, msg) if f[1] != "header"]
        if lists.get(fields) != want:
            errors.append(f"CAN fields {fields} of {msg}: {lists.get(fields)} but the IDL says {want}")
    for name, (_, with_header) in MIRRORS.items():
        if with_header and name not in {m for m, _ in entries}:
            errors.append(f"IDL message {name} has no CAN identifier")


def main():
    src = sys.argv[1]
    consts, idl = parse_idl(f"{src}/idl/edl.idl")
    defines, c = parse_c([f"{src}/fsw/core/fsw_types.h", f"{src}/bus/bus_msg.h"])
    errors = []
    for idl_name, c_name in CONSTANTS.items():
        if consts.get(idl_name) != defines.get(c_name):
            errors.append(f"const {idl_name} = {consts.get(idl_name)} but {c_name} = "
                          f"{defines.get(c_name)}")
    for idl_name, (c_name, with_header) in MIRRORS.items():
        if idl_name not in idl or c_name not in c:
            errors.append(f"{idl_name} / {c_name}: missing on one side")
            continue
        want = ([("bus_header_t", "header", None)] if with_header else []) + c[c_name]
        got = idl[idl_name]
        for i in range(max(len(want), len(got))):
            w = want[i] if i < len(want) else None
            g = got[i] if i < len(got) else None
            if w != g:
                errors.append(f"{idl_name} field {i}: IDL has {g}, {c_name} has {w}")
                break
    union = re.search(r"union\s*\{(.*?)\}\s*body", strip_comments(
        open(f"{src}/bus/bus_msg.h").read()), flags=re.S).group(1)
    mirrored = {c_name for c_name, _ in MIRRORS.values()}
    for t in re.findall(r"(\w+)\s+\w+\s*;", union):
        if t not in mirrored:
            errors.append(f"bus_msg_t carries {t}, which has no IDL message")
    check_can(src, idl, defines, errors)
    for e in errors:
        print("MISMATCH:", e)
    print(f"{len(MIRRORS)} structs, {len(CONSTANTS)} constants and the CAN catalogue checked: "
          f"{'ok' if not errors else f'{len(errors)} mismatches'}")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
