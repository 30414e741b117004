#!/usr/bin/env python3
"""prints the table of src/model/mujoco3_only.cc: the mjcf elements and attributes that a
mujoco 3.x source tree's schema (SRC/src/xml/xml_native_reader.cc) has and debian's 2.2.2
refuses ("unrecognized element" / "unrecognized attribute"). each element and attribute is put
in a one-element model and compiled by libmujoco.so.2.2.2 (ctypes, one process a model: 2.2.2
aborts on some). a name that 2.2.2 takes on some element of that name (joint's type under
composite is new, under body not) is left out: the message names the element, not its parent.

  tools/dev/mujoco3_only_names.py SRC > table.txt
"""
import ctypes
import os
import re
import subprocess
import sys
import tempfile

LIBRARY = "libmujoco.so.2.2.2"


def schema(source):
    """(path, attributes) for each element of the schema table, path a list of names"""
    text = open(os.path.join(source, "src/xml/xml_native_reader.cc")).read()
    start = text.index("std::vector<const char*> MJCF[nMJCF] = {")
    body = text[start:text.index("\n};", start)]
    stack, last, elements = [], None, []
    for entry in re.findall(r"\{([^{}]*)\}", body[body.index("{") + 1:]):
        items = re.findall(r'"([^"]*)"', entry)
        if items == ["<"]:
            stack.append(last)
        elif items == [">"]:
            stack.pop()
        else:
            last = items[0]
            elements.append((stack + [last], items[2:]))
    # frame and replicate are checked outside the table (xml_util.cc)
    elements.append((["mujoco", "body", "frame"], []))
    elements.append((["mujoco", "body", "replicate"], []))
    return elements


def document(path, attribute):
    names = path[1:]
    if names and names[0] == "body":  # the table's top body is the worldbody
        names = ["worldbody"] + names
    if not names:
        return '<mujoco %s="0"/>\n' % attribute
    extra = ' %s="0"' % attribute if attribute else ""
    return "<mujoco>%s<%s%s/>%s</mujoco>\n" % ("".join("<%s>" % n for n in names[:-1]),
                                               names[-1], extra,
                                               "".join("</%s>" % n for n in reversed(names[:-1])))


def compile_message(path):
    """mujoco 2.2.2's error for the file, in a process of its own"""
    run = subprocess.run([sys.executable, __file__, "--compile", path], capture_output=True,
                         text=True)
    return run.stdout.replace("\n", " ")


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--compile":
        mujoco = ctypes.CDLL(LIBRARY)
        mujoco.mj_loadXML.restype = ctypes.c_void_p
        error = ctypes.create_string_buffer(1000)
        model = mujoco.mj_loadXML(sys.argv[2].encode(), None, error, 1000)
        if model:
            mujoco.mj_deleteModel(ctypes.c_void_p(model))
        sys.stdout.write(error.value.decode())
        return
    new_elements, known_elements, new_attributes, known_attributes = set(), set(), set(), set()
    with tempfile.TemporaryDirectory() as folder:
        file = os.path.join(folder, "case.xml")
        for path, attributes in schema(sys.argv[1]):
            element = path[-1]
            for attribute in [None] + attributes:
                with open(file, "w") as out:
                    out.write(document(path, attribute))
                message = compile_message(file)
                unknown = re.search(r"Schema violation: unrecognized element\s+Element '([^']+)'",
                                    message)
                if unknown:
                    new_elements.add(unknown.group(1))
                    break  # its attributes are new with it
                if attribute is None:
                    known_elements.add(element)
                    continue
                refused = re.search(r"Schema violation: unrecognized attribute: '([^']+)'\s+"
                                    r"Element '([^']+)'", message)
                if refused and refused.groups() == (attribute, element):
                    new_attributes.add((element, attribute))
                else:
                    known_attributes.add((element, attribute))
    for element in sorted(new_elements - known_elements):
        print(element)
    for element, attribute in sorted(new_attributes - known_attributes):
        print(element, attribute)


if __name__ == "__main__":
    main()
