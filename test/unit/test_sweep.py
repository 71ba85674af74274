"""Sweeps: the same results serially, on worker processes and on a dask cluster; mergeable files."""
import io
import json

import pytest

from omni_nav.sim.sweep import Progress, merge_records, run_jobs, write_records
from omni_nav.tools import run_scenarios

SWEEP = '''defaults: {robot: omni, timeout: 20.0}
scenarios:
  - {name: obstacle, robot: mecanum, world: single_obstacle, stack: improved}
sweep:
  world: [arena]
  stack: [none]
  kp: [1.0, 2.0]
  seed: [0, 1]
'''


def jobs_of(text, tmp_path):
    path = tmp_path / 'sweep.yaml'
    path.write_text(text)
    spec = run_scenarios.read_yaml(str(path), 'scenario file', ValueError)
    return path, [(name, entry, spec['defaults']) for name, entry in run_scenarios.expand(spec)]


def without_timing(records):
    return [{k: v for k, v in r.items() if k != 'wall_s'} for r in records]


def test_a_sweep_is_every_combination_after_the_listed_scenarios(tmp_path):
    _, jobs = jobs_of(SWEEP, tmp_path)
    assert [name for name, _, _ in jobs] == [
        'obstacle', 'world=arena stack=none kp=1.0 seed=0', 'world=arena stack=none kp=1.0 seed=1',
        'world=arena stack=none kp=2.0 seed=0', 'world=arena stack=none kp=2.0 seed=1']


def test_workers_and_a_dask_cluster_give_the_serial_results_in_order(tmp_path):
    distributed = pytest.importorskip('distributed')
    _, jobs = jobs_of(SWEEP.replace('kp: [1.0, 2.0]', 'kp: [1.0, 2.0, 3.0]'), tmp_path)
    serial = run_jobs(run_scenarios.run_entry, jobs)
    assert len({r['time_s'] for r in serial[1:]}) == 3           # the gains change the runs
    assert all(r['success'] for r in serial)
    local = run_jobs(run_scenarios.run_entry, jobs, workers=2)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        remote = run_jobs(run_scenarios.run_entry, jobs, scheduler=cluster.scheduler_address)
    assert without_timing(local) == without_timing(serial) == without_timing(remote)


def test_progress_counts_every_result_and_ends_the_line():
    stream = io.StringIO()
    bar = Progress(3, stream, label='runs')
    run_jobs(abs, [-1, -2, -3], progress=bar, describe=str)
    lines = stream.getvalue().splitlines()
    assert len(lines) == 3 and lines[-1].startswith('[' + '#' * Progress.WIDTH + '] 3/3 runs')


def test_result_files_merge_and_a_conflicting_result_is_refused(tmp_path):
    a, b, c = (str(tmp_path / n) for n in ('a.jsonl', 'b.jsonl', 'c.jsonl'))
    write_records(a, [dict(key='x', success=True, wall_s=1.0), dict(key='y', success=False, wall_s=2.0)])
    write_records(b, [dict(key='y', success=False, wall_s=9.0), dict(key='z', success=True, wall_s=1.0)])
    assert [r['key'] for r in merge_records([a, b])] == ['x', 'y', 'z']
    write_records(c, [dict(key='x', success=False, wall_s=1.0)])
    with pytest.raises(ValueError, match="'x' has another result"):
        merge_records([a, c])
    with open(c, 'w') as out:
        out.write('not json\n')
    with pytest.raises(ValueError, match='line 1'):
        merge_records([c])


def test_the_cli_writes_results_that_merge_into_the_same_table(tmp_path, capsys):
    path, _ = jobs_of(SWEEP, tmp_path)
    out = str(tmp_path / 'run.jsonl')
    assert run_scenarios.main([str(path), '--workers', '2', '--out', out]) == 0
    table = capsys.readouterr().out
    assert table.count('| yes |') == 5 and '5 of 5 succeeded' in table
    assert len(open(out).read().splitlines()) == 5 and all(json.loads(line)['success'] for line in open(out))
    assert run_scenarios.main(['--merge', out]) == 0
    merged = capsys.readouterr().out
    strip = [line.rsplit('|', 2)[0] for line in table.splitlines()]      # the speed column differs
    assert [line.rsplit('|', 2)[0] for line in merged.splitlines()] == strip


def test_the_cli_refuses_bad_options_and_overrides(tmp_path, capsys):
    path, _ = jobs_of(SWEEP, tmp_path)
    assert run_scenarios.main([str(path), '--workers', '0']) == 2
    path.write_text('scenarios:\n  - {name: a, robot: omni, world: arena, vfh.no_such_field: 1}\n')
    assert run_scenarios.main([str(path)]) == 2
    assert 'no_such_field' in capsys.readouterr().err
    path.write_text('scenarios:\n  - {name: a, robot: omni, world: arena, speed.x: 1}\n')
    assert run_scenarios.main([str(path)]) == 2
    assert 'unknown override speed.x' in capsys.readouterr().err
    assert run_scenarios.main([]) == 2
