"""The command line, run in-process."""

import json

import numpy as np
import pytest

from nutarm.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_fk_degrees_and_radians(capsys):
    code, out, _ = run(capsys, "fk", "0", "90", "1", "-90")
    assert code == 0 and "x = 0.500000 m, y = 0.000000 m, z = 2.600000 m" in out
    code, out, _ = run(capsys, "fk", "0", str(np.pi / 2), "1", str(-np.pi / 2), "--rad", "--json")
    data = json.loads(out)
    assert np.allclose(data["position_m"], [0.5, 0, 2.6], atol=1e-12)


def test_jacobian_json(capsys):
    code, out, _ = run(capsys, "jacobian", "0", "45", "1", "-45", "--frame", "world", "--json")
    data = json.loads(out)
    assert code == 0 and data["rank"] == 4 and np.array(data["jacobian"]).shape == (6, 4)


def test_statics_table_and_json(capsys):
    code, out, _ = run(
        capsys, "statics", "0", "45", "1", "-45", "--wrench", "0", "0", "0", "0", "0", "-10"
    )
    assert code == 0 and "shoulder_pitch" in out and "N·m" in out
    code, out, _ = run(capsys, "statics", "0", "45", "1", "-45", "--json")
    c = np.cos(np.pi / 4)
    expected = 9.81 * (0.10 * 2.1 * c + 0.05 * (2.1 * c + 0.5))
    assert abs(json.loads(out)["gravity_torques"][1] - expected) < 1e-12


def test_errors_go_to_stderr(capsys):
    code, out, err = run(capsys, "fk", "0", "0", "0")
    assert code == 2 and "q has 3 values, the arm has 4 joints" in err
    code, _, err = run(capsys, "fk", "0", "0", "5", "0", "--limits", "raise")
    assert code == 2 and "boom_extension" in err


def test_report_prints_poe_and_dh_agreeing(capsys, tmp_path):
    code, out, _ = run(capsys, "report", "--quick", "--out", str(tmp_path))
    assert code == 0 and (tmp_path / "report.html").exists()
    for name in ("home", "Fig. 7 case 1", "Fig. 7 case 2", "statics"):
        assert f"\n{name}" in out
    diffs = [float(line.split("=")[1]) for line in out.splitlines() if "max |PoE − DH|" in line]
    assert len(diffs) == 4 and max(diffs) < 1e-12


@pytest.mark.parametrize("argv", [["--help"], ["fk", "--help"]])
def test_help(capsys, argv):
    with pytest.raises(SystemExit) as e:
        main(argv)
    assert e.value.code == 0 and "usage" in capsys.readouterr().out
