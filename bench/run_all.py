#!/usr/bin/env python3
"""make bench: run every benchmark and collect the tables in bench/RESULTS.md."""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
BENCHES = ['bench_controller.py']


def main():
    quick = '--full' not in sys.argv
    chunks = []
    for name in BENCHES:
        print('== %s' % name, flush=True)
        args = [sys.executable, os.path.join(HERE, name)] + ([] if quick else ['--full'])
        out = subprocess.run(args, capture_output=True, text=True, check=False)
        sys.stdout.write(out.stdout)
        if out.returncode != 0:
            sys.stderr.write(out.stderr)
            raise SystemExit('%s failed' % name)
        chunks.append(out.stdout)
    with open(os.path.join(HERE, 'RESULTS.md'), 'w') as res:
        res.write('# omni_nav benchmark results\n\nWritten by `make bench`.\n' + ''.join(chunks))
    print('wrote bench/RESULTS.md')


if __name__ == '__main__':
    main()
