#!/usr/bin/env python3
"""ros2_idl.py: the ROS 2 message types vbrl speaks (idl/ros2/CMakeLists.txt runs it at build time),
from their .msg definitions to one IDL file that idlc compiles, in three steps:

1. ROS 1 to ROS 2 .msg: Debian's ros-*-msgs packages hold ROS 1's .msg files, in which a bare
   `Header` field means std_msgs/Header (genmsg's rule); ROS 2 spells it `std_msgs/Header`. That
   one spelling is rewritten; every other line is kept. (std_msgs/Header and builtin_interfaces/Time
   themselves differ between ROS 1 and ROS 2 and come from idl/ros2/, written from ROS 2's.)
2. .msg to .idl: ROS 2's own adapter (`rosidl translate --to idl`, python3-rosidl), one call per
   package, exactly as rosidl_cmake does it in a ROS 2 build.
3. rmw_cyclonedds' names: ROS 2's `pkg::msg::Type` is `pkg::msg::dds_::Type_` on the DDS wire (the
   rmw adds the dds_ module and the trailing underscore), so every struct and every reference to
   one is renamed so, the #include lines are dropped and the files are written into one, each type
   after the types it uses. A typedef that two files of a package both declare (rosidl writes
   `typedef double double__36[36];` in each that has a float64[36]) is kept once, and the
   @verbatim annotations (the .msg comments, which idlc skips with a warning each) are left out.

Usage: ros2_idl.py --rosidl PATH --work DIR --output FILE pkg/Type=path/to/Type.msg ...
"""
import argparse
import pathlib
import re
import subprocess
import sys

ROS1_BARE_HEADER = re.compile(r'^(\s*)Header(\s)', re.MULTILINE)
INCLUDE = re.compile(r'^#include "(\w+)/msg/(\w+)\.idl"\s*$', re.MULTILINE)
TYPE_REFERENCE = re.compile(r'\b(\w+)::msg::(\w+)\b')
STRUCT = re.compile(r'^(\s*)struct (\w+) \{', re.MULTILINE)
TYPEDEF = re.compile(r'^\s*typedef [^;]+;\n', re.MULTILINE)


def fail(message):
    sys.exit(f'ros2_idl.py: {message}')


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--rosidl', required=True, help='the rosidl command (rosidl-tools)')
    parser.add_argument('--work', required=True, type=pathlib.Path, help='folder for the intermediate .msg and .idl files')
    parser.add_argument('--output', required=True, type=pathlib.Path, help='the one IDL file to write')
    parser.add_argument('messages', nargs='+', help='pkg/Type=path/to/Type.msg')
    args = parser.parse_args()
    messages = {}
    for spec in args.messages:
        name, _, path = spec.partition('=')
        package, _, type_name = name.partition('/')
        if not package or not type_name or not path:
            fail(f'"{spec}" is not pkg/Type=path/to/Type.msg')
        messages[(package, type_name)] = pathlib.Path(path)
    return args, messages


def write_ros2_msg(work, package, type_name, source):
    """Step 1: the .msg in ROS 2's spelling under work/msg/<pkg>/msg/; returns the package folder."""
    try:
        text = source.read_text(encoding='utf-8')
    except OSError as e:
        fail(f'cannot read {package}/{type_name} from {source}: {e.strerror}')
    package_dir = work / 'msg' / package
    (package_dir / 'msg').mkdir(parents=True, exist_ok=True)
    (package_dir / 'msg' / f'{type_name}.msg').write_text(ROS1_BARE_HEADER.sub(r'\1std_msgs/Header\2', text), encoding='utf-8')
    return package_dir


def translate(rosidl, work, package, package_dir, type_names):
    """Step 2: rosidl's adapter writes work/idl/<pkg>/msg/<Type>.idl."""
    files = [f'{package_dir}:msg/{t}.msg' for t in type_names]
    result = subprocess.run([rosidl, 'translate', '--to', 'idl', '-o', str(work / 'idl' / package), package, *files],
                            capture_output=True, text=True)
    if result.returncode != 0:
        fail(f'rosidl translate of {package} failed ({result.returncode}): {result.stderr.strip()}')


def without_verbatim(idl):
    """The IDL without its @verbatim (...) annotations; their quoted text may hold parentheses."""
    out, at = [], 0
    while (start := idl.find('@verbatim', at)) >= 0:
        out.append(idl[at:start])
        depth, quoted, i = 0, False, idl.index('(', start)
        while True:
            c = idl[i]
            if quoted:
                quoted = c != '"' or idl[i - 1] == '\\'
            elif c == '"':
                quoted = True
            elif c == '(':
                depth += 1
            elif c == ')':
                depth -= 1
                if depth == 0:
                    break
            i += 1
        at = i + 1
    out.append(idl[at:])
    return re.sub(r'^[ \t]*\n', '', ''.join(out), flags=re.MULTILINE)


def rmw_names(package, type_name, idl):
    """Step 3 for one file: the body of its msg module, renamed to rmw_cyclonedds' DDS names."""
    opening, closing = f'module {package} {{\n  module msg {{\n', '  };\n};'
    start, end = idl.find(opening), idl.rstrip().rfind(closing)
    if start < 0 or end < start:
        fail(f'{package}/{type_name}.idl is not laid out as rosidl writes it (module {package} {{ module msg {{ ... }}; }};)')
    body = idl[start + len(opening):end]
    body = TYPE_REFERENCE.sub(r'\1::msg::dds_::\2_', body)
    return STRUCT.sub(r'\1struct \2_ {', body)


def ordered(messages, includes):
    """Every type after the types it uses (depth first over the #include lines)."""
    done, order = set(), []

    def visit(key, path):
        if key in done:
            return
        if key in path:
            fail(f'the messages include each other: {" -> ".join("/".join(k) for k in path + [key])}')
        if key not in messages:
            fail(f'{path[-1][0]}/{path[-1][1]} uses {key[0]}/{key[1]}, which is not among the messages given')
        for used in includes[key]:
            visit(used, path + [key])
        done.add(key)
        order.append(key)

    for key in sorted(messages):
        visit(key, [])
    return order


def main():
    args, messages = parse_arguments()
    packages = {}
    for (package, type_name), source in sorted(messages.items()):
        packages.setdefault(package, (write_ros2_msg(args.work, package, type_name, source), []))[1].append(type_name)
    for package, (package_dir, type_names) in packages.items():
        translate(args.rosidl, args.work, package, package_dir, type_names)
    bodies, includes = {}, {}
    for package, type_name in messages:
        idl = (args.work / 'idl' / package / 'msg' / f'{type_name}.idl').read_text(encoding='iso-8859-1')
        includes[(package, type_name)] = [(m.group(1), m.group(2)) for m in INCLUDE.finditer(idl)]
        bodies[(package, type_name)] = rmw_names(package, type_name, without_verbatim(INCLUDE.sub('', idl)))
    out = ['// ROS 2 message types in rmw_cyclonedds\' DDS names, generated by idl/ros2/ros2_idl.py from',
           '// their .msg definitions through rosidl translate: do not edit.', '']
    typedefs = set()  # (package, declaration) already written
    for package, type_name in ordered(messages, includes):
        body = bodies[(package, type_name)]
        for typedef in TYPEDEF.findall(body):
            if (package, typedef.strip()) in typedefs:
                body = body.replace(typedef, '', 1)
            typedefs.add((package, typedef.strip()))
        out += [f'// {package}/msg/{type_name}', f'module {package} {{ module msg {{ module dds_ {{',
                body.rstrip(), '}; }; };', '']
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text('\n'.join(out), encoding='utf-8')


if __name__ == '__main__':
    main()
