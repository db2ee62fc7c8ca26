"""A DISCON.IN written for an older ROSCO runs with the installed ROSCO after ROSCO's own version-update rules
(openfloat/io/rosco_migration.py). The user's deck of ../shared/reference/dtu10mw_rwt (ROSCO 2.6.0 tuning) is
the case: unmigrated, ROSCO 2.10 stops at its first call for want of F_VSRefSpdCornerFreq."""

from __future__ import annotations

import pytest

from openfloat.core.paths import reference_root

CASE = reference_root() / "dtu10mw_rwt" / "openfast_v3" / "2_1SteadyWind10ms"
DISCON = CASE / "Control" / "DTU_10MW_RWT_DISCON.IN"

pytestmark = pytest.mark.skipif(not DISCON.is_file(), reason=f"reference deck not found: {DISCON}")


def test_rules_on_a_rosco_2_6_file(tmp_path):
    from openfloat.io.discon_in import read_discon_in
    from openfloat.io.rosco_migration import migrate_discon_in, migration_updates, rosco_file_version

    assert rosco_file_version(DISCON) == (2, 6, 0)
    old = read_discon_in(DISCON)
    up = migration_updates(old)
    assert up["F_VSRefSpdCornerFreq"] == old["F_WECornerFreq"]            # rule 4
    assert (up["VS_ControlMode"], up["VS_ConstPower"]) == (2, 0)          # rule 1: old mode 2 = TSR + const torque
    assert up["F_NumNotchFilts"] == 0                                     # rule 2: F_NotchType 0
    assert up["Ind_BldPitch"] == [old["Ind_BldPitch"]] * 3                # rule 3
    out, _ = migrate_discon_in(DISCON, tmp_path / "x.IN")
    new = read_discon_in(out)
    for k, v in up.items():
        assert new[k] == v, k
    for k, v in old.items():                                              # everything else as the user wrote it
        if k not in up and not isinstance(v, str):
            assert new[k] == v, k
    assert DISCON.read_text() != out.read_text()                          # the user's file is not touched


def test_current_files_are_not_migrated():
    from openfloat.io.rosco_data import rosco_test_cases_dir
    from openfloat.io.rosco_migration import needs_migration

    try:
        path = rosco_test_cases_dir() / "NREL-5MW" / "DISCON.IN"
    except Exception as exc:  # noqa: BLE001
        pytest.skip(f"rosco not installed ({exc})")
    assert not needs_migration(path)


@pytest.mark.turbines
def test_old_file_runs_with_installed_rosco(tmp_path):
    """The DTU 10-MW v3 deck (ROSCO 2.6.0 DISCON.IN) runs with ROSCO's rules applied, and is announced;
    with migrate: off ROSCO refuses it at its first call (exit status 2 through the CLI)."""
    from openfloat.core.errors import OpenfloatError
    from openfloat.io.openfast_deck.fst import load_openfast_deck
    from openfloat.simulation import run

    try:
        from openfloat.io.rosco_data import discon_library
        discon_library()
    except Exception as exc:  # noqa: BLE001
        pytest.skip(f"ROSCO library not available ({exc})")
    fst = CASE / "DTU_10MW_RWT.fst"
    with pytest.warns(UserWarning, match="version-update rules"):
        r = run(load_openfast_deck(fst), t_max=0.5)
    assert r.diverged is None and r.summary["t_end_s"] == pytest.approx(0.5)
    with pytest.raises(OpenfloatError, match="F_VSRefSpdCornerFreq"):
        run(load_openfast_deck(fst, overrides={"servo": {"discon": {"migrate": "off"}}}), t_max=0.5)
