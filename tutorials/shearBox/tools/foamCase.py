"""Small helpers the shear-box validations share: a failure message and an entry of a case's
dictionary read with foamDictionary (the case's own expansion of macros and includes)."""
import subprocess
import sys


def fail(message):
    """Print "validate.py: ERROR: message" and exit with status 2."""
    print(f"validate.py: ERROR: {message}", file=sys.stderr)
    sys.exit(2)


def foam_value(case, path, entry):
    """The value of `entry` in the dictionary `path` of `case`, as foamDictionary prints it."""
    try:
        out = subprocess.run(["foamDictionary", "-entry", entry, "-value", path],
                             cwd=case, capture_output=True, text=True, check=True)
    except FileNotFoundError:
        fail("foamDictionary not found (source tools/foam-env.sh)")
    except subprocess.CalledProcessError as e:
        fail(f"foamDictionary -entry {entry} {path}: {e.stderr.strip()[-400:]}")
    return out.stdout.strip()
