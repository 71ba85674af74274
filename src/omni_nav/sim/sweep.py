"""Run many headless jobs: in this process, on local worker processes, or on a dask cluster.

``run_jobs(fn, jobs, workers, scheduler)`` calls ``fn(job)`` for every job and
returns the results in job order whatever ran them, so a sweep on a cluster
gives what a serial run gives (each scenario carries its own seed; nothing
depends on which worker ran it).  ``scheduler`` is the address of a
dask.distributed scheduler (Debian's python3-distributed; ``dask-scheduler``
on one machine, ``dask-worker ADDRESS`` on each of the others, every one with
omni_nav importable).  Progress goes to a :class:`Progress` bar on stderr.

Results are records (dicts of JSON values) with a ``key`` naming the job;
:func:`write_records` stores them as JSON lines and :func:`merge_records`
joins files from several runs (a sweep split over machines or days),
refusing a key that two files give different results for.
"""
import json
import multiprocessing
import sys
import time


class Progress:
    """A one-line progress bar on a stream: done / total, elapsed and estimated time left."""

    WIDTH = 30

    def __init__(self, total, stream=None, label='jobs'):
        self.total, self.done, self.label = total, 0, label
        self.stream = stream if stream is not None else sys.stderr
        self.start = time.monotonic()

    def step(self, note=''):
        self.done += 1
        elapsed = time.monotonic() - self.start
        left = elapsed / self.done * (self.total - self.done)
        filled = int(self.WIDTH * self.done / max(self.total, 1))
        tty = self.stream.isatty()        # a terminal redraws one line, a log gets one per result
        self.stream.write('%s[%s%s] %d/%d %s, %.0f s, ~%.0f s left %s%s' % (
            '\r' if tty else '', '#' * filled, '.' * (self.WIDTH - filled), self.done, self.total, self.label,
            elapsed, left, note, '\n' if self.done == self.total or not tty else ''))
        self.stream.flush()


def _indexed(args):
    fn, index, job = args
    return index, fn(job)


def run_jobs(fn, jobs, workers=1, scheduler=None, progress=None, describe=None):
    """[fn(job) for job in jobs], computed serially (``workers`` 1), on ``workers`` local
    processes or on the dask cluster at ``scheduler``; ``fn`` must be a module-level function.
    ``progress``: a Progress stepped once per result, with ``describe(result)`` as its note."""
    jobs = list(jobs)
    if workers < 1:
        raise ValueError('workers must be >= 1, got %r' % (workers,))
    results = [None] * len(jobs)

    def note(index, result):
        results[index] = result
        if progress is not None:
            progress.step(describe(result) if describe else '')

    if scheduler:
        try:
            from distributed import Client, as_completed
        except ImportError:
            raise RuntimeError('--scheduler needs dask.distributed (Debian: python3-distributed)') from None
        with Client(scheduler) as client:
            futures = client.map(fn, jobs, pure=False)
            index = {future.key: i for i, future in enumerate(futures)}
            for future in as_completed(futures):
                note(index[future.key], future.result())
    elif workers > 1:
        with multiprocessing.Pool(workers) as pool:
            for index, result in pool.imap_unordered(_indexed, [(fn, i, job) for i, job in enumerate(jobs)]):
                note(index, result)
    else:
        for index, job in enumerate(jobs):
            note(index, fn(job))
    return results


def write_records(path, records):
    """Store ``records`` (dicts with a ``key``) as JSON lines."""
    with open(path, 'w') as out:
        for record in records:
            out.write(json.dumps(record, sort_keys=True) + '\n')


def merge_records(paths):
    """The records of several JSON-lines files, in first-seen order; a key given different
    results by two files raises ValueError (the same result twice is kept once)."""
    merged = {}
    for path in paths:
        with open(path) as stream:
            for number, line in enumerate(stream, 1):
                if not line.strip():
                    continue
                try:
                    record = json.loads(line)
                    key = record['key']
                except (ValueError, KeyError, TypeError):
                    raise ValueError('%s line %d is not a result record' % (path, number)) from None
                if key in merged and _outcome(merged[key]) != _outcome(record):
                    raise ValueError('%s: %r has another result in an earlier file' % (path, key))
                merged.setdefault(key, record)
    return list(merged.values())


def _outcome(record):
    """A record without its timings (wall time differs between machines, not the result)."""
    return {k: v for k, v in record.items() if k not in ('wall_s', 'host')}
