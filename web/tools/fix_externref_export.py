#!/usr/bin/env python3
"""Repair (or just check) the `__wbindgen_externrefs` table export of a wasm-bindgen module.

Why: Debian 12's binaryen 108 `wasm-opt` (even with no passes) rewrites the export of the second
table (`__wbindgen_externrefs`, element type externref) to point at table 0 (the funcref
indirect-call table). The page then dies in `__wbindgen_init_externref_table` with
"TypeError: WebAssembly.Table.set(): Argument 1 is invalid for table: function-typed object must
be null (if nullable) or a Wasm function object". binaryen >= 116 does not have this bug.

Usage: fix_externref_export.py IN.wasm [OUT.wasm]   (without OUT: check only, exit 1 if broken)
"""
import sys

EXTERNREF = 0x6F  # wasm reftype byte for externref


def leb(buf, i):
    """Decodes an unsigned LEB128 at buf[i]; returns (value, next index)."""
    result = shift = 0
    while True:
        byte = buf[i]
        i += 1
        result |= (byte & 0x7F) << shift
        shift += 7
        if byte < 0x80:
            return result, i


def main():
    data = bytearray(open(sys.argv[1], "rb").read())
    out = sys.argv[2] if len(sys.argv) > 2 else None
    assert data[:4] == b"\0asm", "not a wasm module"
    tables, status, i = [], "no __wbindgen_externrefs export (not an externref build?)", 8
    while i < len(data):
        section_id = data[i]
        size, j = leb(data, i + 1)
        end = j + size
        if section_id == 2:  # imports: imported tables come first in the table index space
            count, k = leb(data, j)
            for _ in range(count):
                for _ in range(2):  # module name, field name
                    n, k = leb(data, k)
                    k += n
                kind = data[k]
                k += 1
                if kind == 0:  # func: type index
                    _, k = leb(data, k)
                elif kind == 1:  # table: reftype + limits
                    tables.append(data[k])
                    flags = data[k + 1]
                    _, k = leb(data, k + 2)
                    if flags & 1:
                        _, k = leb(data, k)
                elif kind == 2:  # memory: limits
                    flags = data[k]
                    _, k = leb(data, k + 1)
                    if flags & 1:
                        _, k = leb(data, k)
                elif kind == 3:  # global: valtype + mutability
                    k += 2
                else:
                    raise SystemExit(f"unsupported import kind {kind}")
        elif section_id == 4:  # tables
            count, k = leb(data, j)
            for _ in range(count):
                tables.append(data[k])
                flags = data[k + 1]
                _, k = leb(data, k + 2)
                if flags & 1:
                    _, k = leb(data, k)
        elif section_id == 7:  # exports
            count, k = leb(data, j)
            for _ in range(count):
                n, k = leb(data, k)
                name = data[k:k + n].decode()
                k += n
                kind = data[k]
                idx_pos = k + 1
                idx, k = leb(data, idx_pos)
                if kind == 1 and name == "__wbindgen_externrefs":
                    if tables[idx] == EXTERNREF:
                        status = f"ok: __wbindgen_externrefs -> table {idx} (externref)"
                    else:
                        want = tables.index(EXTERNREF)
                        status = f"BROKEN: __wbindgen_externrefs -> table {idx} (type 0x{tables[idx]:02x})"
                        if out:
                            # Same LEB length for small indices, so patch in place.
                            assert want < 0x80 and k - idx_pos == 1
                            data[idx_pos] = want
                            status += f", fixed -> table {want}"
        i = end
    print(status)
    if out:
        open(out, "wb").write(data)
    elif status.startswith("BROKEN"):
        sys.exit(1)


if __name__ == "__main__":
    main()
