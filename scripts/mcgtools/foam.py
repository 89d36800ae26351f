"""OpenFOAM dictionaries: read and set entries with OpenFOAM's own foamDictionary (so that the
case files are parsed as OpenFOAM parses them, not matched by regular expressions), and the
FoamFile header of files the generators write.
"""
import os
import shlex
import subprocess


def foam_env(env=None):
    e = dict(os.environ if env is None else env)
    e.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    return e


def _run(args):
    p = subprocess.run(["foamDictionary"] + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=foam_env())
    if p.returncode != 0:
        raise RuntimeError("foamDictionary %s failed:\n%s" % (" ".join(args), p.stdout.decode(errors="replace")[-2000:]))
    return p.stdout.decode(errors="replace")


def get_entry(path, entry):
    """the value of entry (a/b for sub-dictionaries) in the dictionary file path, as text"""
    return _run([path, "-entry", entry, "-value"]).strip()


def set_entry(path, entry, value):
    """set entry to value (text as it would stand in the file, without the ';')"""
    _run([path, "-entry", entry, "-set", str(value)])


def string_list(text):
    """the words of an OpenFOAM list of strings: '( "-var" "l" "4" )' -> ['-var', 'l', '4']"""
    t = text.strip()
    if not (t.startswith("(") and t.endswith(")")):
        raise ValueError("not a list: %r" % text)
    return shlex.split(t[1:-1])


def to_string_list(words):
    """the inverse of string_list"""
    return "(" + " ".join('"%s"' % w.replace('"', '\\"') for w in words) + ")"


def header(cls, obj):
    """the FoamFile header of a file of class cls holding object obj"""
    return "FoamFile { version 2.0; format ascii; class %s; object %s; }\n" % (cls, obj)
