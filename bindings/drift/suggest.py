#!/usr/bin/env python3
"""Draft declarations for what the bindings' drift tests report missing (a development aid, not
run by the build or CI: review every line it prints before pasting it into the binding's file).

   bindings/drift/suggest.py [--write] [INCLUDE_DIR [BUILD_INCLUDE_DIR]]   (defaults: include, build/include)

Reads the public headers as the C compiler sees them (cc -E), compares with the declarations in
manikin-sys/src/lib.rs, csharp/src/Native.cs and java/.../capi/Capi.java, and prints, per
binding, the functions, structs, constants and handle types that are missing, written in that
binding's conventions (docs/bindings.md, "Adding a C function to the bindings"). With --write
it inserts them into the three files instead (then build, run `ctest -R bindings`, review the diff
and every FIXME, which marks a C type the drafts do not know).
"""
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RUST = os.path.join(ROOT, 'bindings/rust/manikin-sys/src/lib.rs')
CS = os.path.join(ROOT, 'bindings/csharp/src/Native.cs')
JAVA = os.path.join(ROOT, 'bindings/java/src/main/java/manikin/capi/Capi.java')
OUT_SCALARS = {'min', 'max', 'local_space', 'major', 'minor', 'needed', 'out_index'}
SCALARS = {'int', 'size_t', 'uint32_t', 'int32_t', 'uint64_t', 'int64_t', 'double', 'float', 'uint8_t',
           'int8_t', 'uint16_t', 'int16_t'}


def headers(inc, build_inc):
    cc = os.environ.get('CC', 'cc')
    return subprocess.run([cc, '-E', '-P', '-I' + inc, '-I' + build_inc, os.path.join(inc, 'manikin/manikin.h')],
                          check=True, capture_output=True, text=True).stdout


def parse(pre, inc):
    flat = ' '.join(pre.split())
    funcs = []
    for decl in flat.split(';'):
        if 'visibility("default")' not in decl:
            continue
        decl = decl.replace('__attribute__((visibility("default")))', '').strip()
        m = re.match(r'(.*?)\b(mnk_\w+) *\((.*)\)$', decl)
        ret, name, args = m.group(1).strip().replace(' *', '*'), m.group(2), m.group(3).strip()
        params = []
        if args != 'void':
            for a in args.split(','):
                a = ' '.join(a.split())
                arr = re.search(r'\[(\d+)\]', a)
                mm = re.match(r'(.*?)(\w+)$', re.sub(r'\[\d+\]', '', a))
                t = mm.group(1).strip() + (' *' if arr else '')
                params.append((t.replace(' *', '*').replace('* ', '*'), mm.group(2)))
        funcs.append((ret, name, params))
    opaque = sorted(set(re.findall(r'typedef struct (mnk_\w+) \1;', pre)))
    structs = []
    for m in re.finditer(r'typedef struct (mnk_\w+) *\{(.*?)\} *\1;', pre, re.S):
        fields = []
        for d in m.group(2).split(';'):
            d = ' '.join(d.split())
            if not d:
                continue
            arr = re.search(r'\[(\d+)\]', d)
            mm = re.match(r'(.*?)(\w+)$', re.sub(r'\[\d+\]', '', d))
            fields.append((mm.group(1).strip(), mm.group(2), int(arr.group(1)) if arr else None))
        structs.append((m.group(1), fields))
    consts = []
    for path in sorted(os.listdir(os.path.join(inc, 'manikin'))):
        if path.endswith('.h'):
            for line in open(os.path.join(inc, 'manikin', path)):
                m = re.match(r'#define (MNK_[A-Z0-9_]+) +(-?[0-9][0-9a-fA-FxXuU]*)', line)
                if m:
                    consts.append((m.group(1), int(m.group(2).rstrip('uU'), 0)))
    return funcs, opaque, structs, consts


def base_of(t):
    return t.replace('const ', '').replace('*', '').strip()


def camel(s):
    return ''.join(w.capitalize() for w in s[4:].split('_'))


# ---- Rust -----------------------------------------------------------------------------------
R_SCALAR = {'int': 'c_int', 'size_t': 'usize', 'uint32_t': 'u32', 'int32_t': 'i32', 'uint64_t': 'u64',
            'int64_t': 'i64', 'double': 'f64', 'float': 'f32', 'uint8_t': 'u8', 'int8_t': 'i8', 'uint16_t': 'u16',
            'int16_t': 'i16', 'char': 'c_char', 'void': 'c_void', 'mnk_progress_cb': 'mnk_progress_cb'}


def rust_type(t):
    if re.match(r'const (\w+)\*const\*', t):
        return '*const *const ' + R_SCALAR.get(base_of(t), base_of(t))
    b = R_SCALAR.get(base_of(t), base_of(t))
    n = t.count('*')
    if n == 0:
        return b
    if n == 1:
        return ('*const ' if t.startswith('const') else '*mut ') + b
    return '*mut *mut ' + b


def rid(n):
    return 'r#' + n if n in {'type', 'ref', 'fn', 'box', 'in', 'loop', 'match', 'move', 'mut', 'self', 'use', 'impl'} else n


def rust(funcs, opaque, structs, consts, text):
    sections = {}
    sections['opaque! {\n'] = ['    %s,' % o for o in opaque if not re.search(r'\b%s\b,' % o, text)]
    sections['c_constants! {\n'] = ['    %s: %s = %d;' % (c, 'u32' if c.endswith('_VERSION') else 'c_int', v)
                                    for c, v in consts if not re.search(r'\b%s:' % c, text)]
    out = sections['c_structs! {\n'] = []
    for name, fields in structs:
        if not re.search(r'pub struct %s \{' % name, text):
            out.append('    pub struct %s {' % name)
            out += ['        pub %s: %s,' % (rid(f), ('[%s; %d]' % (rust_type(t), n)) if n else rust_type(t))
                    for t, f, n in fields]
            out.append('    }')
    out = sections['c_functions! {\n'] = []
    for ret, name, params in funcs:
        if not re.search(r'pub fn %s\(' % name, text):
            r = '' if ret == 'void' else ' -> ' + rust_type(ret)
            out.append('    pub fn %s(%s)%s;' % (name, ', '.join('%s: %s' % (rid(n), rust_type(t)) for t, n in params), r))
    return sections


def insert_rust(text, sections):
    """Appends each section's lines at the end of its macro block (the block closes with a "}" line)."""
    for start, lines in sections.items():
        if lines:
            i = text.index(start)
            j = text.index('\n}\n', i)
            text = text[:j] + '\n' + '\n'.join(lines) + text[j:]
    return text


# ---- C# -------------------------------------------------------------------------------------
CS_SCALAR = {'int': 'int', 'size_t': 'UIntPtr', 'uint32_t': 'uint', 'int32_t': 'int', 'uint64_t': 'ulong',
             'int64_t': 'long', 'double': 'double', 'float': 'float', 'uint8_t': 'byte', 'int8_t': 'sbyte',
             'uint16_t': 'ushort', 'int16_t': 'short'}
CS_KEYWORDS = {'out', 'ref', 'in', 'params', 'checked', 'fixed', 'base', 'object', 'string', 'event', 'lock', 'operator'}


def cid(n):
    return '@' + n if n in CS_KEYWORDS else n


def cs_param(t, n, fname, opaque):
    b, ptrs = base_of(t), t.count('*')
    if re.match(r'const (\w+)\*const\*', t):
        return 'IntPtr[] ' + n
    if ptrs == 0:
        return CS_SCALAR.get(b, 'FIXME_' + b) + ' ' + cid(n)
    if b in opaque:
        if ptrs == 2:
            return 'out %sHandle %s' % (camel(b), cid(n))
        return ('IntPtr ' if fname.endswith('_free') else camel(b) + 'Handle ') + cid(n)
    if b == 'char':
        return 'byte[] ' + cid(n)
    if b.startswith('mnk_'):
        if n == 'out' and not t.startswith('const'):
            return 'out %s %s' % (b, cid(n))
        return 'ref %s %s  /* or [Out] %s[] for an array */' % (b, cid(n), b)
    if n in OUT_SCALARS or (n == 'out' and b == 'size_t'):
        return 'out %s %s' % (CS_SCALAR[b], cid(n))
    return ('' if t.startswith('const') else '[Out] ') + CS_SCALAR.get(b, 'FIXME_' + b) + '[] ' + cid(n)


def csharp(funcs, opaque, structs, consts, text):
    sections = {}
    sections['consts'] = ['    internal const %s %s = %d;' % ('uint' if c.endswith('_VERSION') else 'int', c, v)
                          for c, v in consts if not re.search(r'\b%s =' % c, text)]
    out = sections['funcs'] = []
    for ret, name, params in funcs:
        if not re.search(r'\b%s\(' % name, text):
            r = {'void': 'void', 'const char*': 'IntPtr'}.get(ret) or CS_SCALAR.get(ret) or 'IntPtr'
            out.append('    [DllImport(Lib, CallingConvention = CallingConvention.Cdecl)]')
            out.append('    internal static extern %s %s(%s);' % (r, name, ', '.join(cs_param(t, n, name, opaque) for t, n in params)))
    out = sections['structs'] = []
    for name, fields in structs:
        if not re.search(r'internal struct %s \{' % name, text):
            out.append('  [StructLayout(LayoutKind.Sequential)]\n  internal struct %s {' % name)
            for t, f, n in fields:
                b = base_of(t)
                ty = 'IntPtr' if ('*' in t or b == 'mnk_progress_cb') else ('byte' if b == 'char' else CS_SCALAR.get(b, b))
                out.append(('    [MarshalAs(UnmanagedType.ByValArray, SizeConst = %d)] public %s[] %s;' % (n, ty, cid(f)))
                           if n else '    public %s %s;' % (ty, cid(f)))
            out.append('  }')
    out = sections['handles'] = []
    for o in opaque:
        h = camel(o) + 'Handle'
        if not re.search(r'class %s\b' % h, text):
            out.append('  internal sealed class %s : SafeHandle {\n    internal %s() : base(IntPtr.Zero, true) {}\n'
                       '    public override bool IsInvalid { get { return handle == IntPtr.Zero; } }\n'
                       '    protected override bool ReleaseHandle() { Native.mnk_%s_free(handle); return true; }\n  }'
                       % (h, h, o[4:]))
    return sections


def insert_csharp(text, sections):
    if sections['consts']:
        i = text.rindex('    internal const ')
        i = text.index('\n', i) + 1
        text = text[:i] + '\n'.join(sections['consts']) + '\n' + text[i:]
    if sections['funcs']:
        i = text.index('\n  }\n\n  [UnmanagedFunctionPointer')
        text = text[:i] + '\n' + '\n'.join(sections['funcs']) + text[i:]
    if sections['structs']:
        i = text.index('  internal sealed class ')
        text = text[:i] + '\n'.join(sections['structs']) + '\n' + text[i:]
    if sections['handles']:
        i = text.rindex('\n}')
        text = text[:i] + '\n' + '\n'.join(sections['handles']) + text[i:]
    return text


# ---- Java -----------------------------------------------------------------------------------
J_SCALAR = {'int': 'int', 'size_t': 'long', 'uint32_t': 'int', 'int32_t': 'int', 'uint64_t': 'long', 'int64_t': 'long',
            'double': 'double', 'float': 'float', 'uint8_t': 'byte', 'int8_t': 'byte', 'uint16_t': 'short',
            'int16_t': 'short'}
J_REF = {'double': 'DoubleByReference', 'int': 'IntByReference', 'int32_t': 'IntByReference',
         'uint32_t': 'IntByReference', 'size_t': 'LongByReference', 'uint64_t': 'LongByReference'}


def java_param(t, n, opaque):
    b, ptrs = base_of(t), t.count('*')
    if re.match(r'const (\w+)\*const\*', t):
        return 'Pointer ' + n
    if ptrs == 0:
        return J_SCALAR.get(b, 'FIXME_' + b) + ' ' + n
    if b in opaque:
        return ('PointerByReference ' if ptrs == 2 else 'Pointer ') + n
    if b == 'char':
        return ('String ' if t.startswith('const') else 'byte[] ') + n
    if b.startswith('mnk_'):
        return b + ' ' + n + ' /* or Pointer for an array */'
    if n in OUT_SCALARS or (n == 'out' and b == 'size_t'):
        return J_REF.get(b, 'FIXME_' + b) + ' ' + n
    return {'double': 'DoubleBuffer ', 'float': 'FloatBuffer ', 'size_t': 'long[] '}.get(b, 'IntBuffer ') + n


def java(funcs, opaque, structs, consts, text):
    sections = {}
    sections['consts'] = ['  public static final int %s = %d;' % (c, v) for c, v in consts if not re.search(r'\b%s =' % c, text)]
    out = sections['structs'] = []
    for name, fields in structs:
        if not re.search(r'class %s extends' % name, text):
            out.append('  @Structure.FieldOrder({%s})\n  public static class %s extends CStruct {'
                       % (', '.join('"%s"' % f for _, f, _ in fields), name))
            for t, f, n in fields:
                b = base_of(t)
                ty = 'mnk_progress_cb' if b == 'mnk_progress_cb' else ('Pointer' if '*' in t else
                                                                       ('byte' if b == 'char' else J_SCALAR.get(b, b)))
                out.append('    public %s[] %s = new %s[%d];' % (ty, f, ty, n) if n else '    public %s %s;' % (ty, f))
            out.append('  }')
    out = sections['funcs'] = []
    for ret, name, params in funcs:
        if not re.search(r'\b%s\(' % name, text):
            r = {'void': 'void', 'const char*': 'String'}.get(ret) or J_SCALAR.get(ret) or 'Pointer'
            out.append('  public static native %s %s(%s);' % (r, name, ', '.join(java_param(t, n, opaque) for t, n in params)))
    return sections


def insert_java(text, sections):
    if sections['consts']:
        i = text.rindex('  public static final int MNK_')
        i = text.index('\n', i) + 1
        text = text[:i] + '\n'.join(sections['consts']) + '\n' + text[i:]
    if sections['structs']:
        i = text.index('  public static native ')
        i = text.rindex('\n\n', 0, i) + 1
        text = text[:i] + '\n'.join(sections['structs']) + '\n' + text[i:]
    if sections['funcs']:
        i = text.rindex('\n}')
        text = text[:i] + '\n' + '\n'.join(sections['funcs']) + text[i:]
    return text


def main():
    args = sys.argv[1:]
    write = '--write' in args
    args = [a for a in args if a != '--write']
    inc = args[0] if args else os.path.join(ROOT, 'include')
    build_inc = args[1] if len(args) > 1 else os.path.join(ROOT, 'build/include')
    api = parse(headers(inc, build_inc), inc)
    for title, path, draft, insert in (('Rust', RUST, rust, insert_rust), ('C#', CS, csharp, insert_csharp),
                                       ('Java', JAVA, java, insert_java)):
        text = open(path).read()
        sections = draft(*api, text)
        lines = [line for part in sections.values() for line in part]
        print('==== %s: %s (%d lines missing)' % (title, os.path.relpath(path, ROOT), len(lines)))
        if write:
            open(path, 'w').write(insert(text, sections))
        else:
            print('\n'.join(lines))


if __name__ == '__main__':
    main()
