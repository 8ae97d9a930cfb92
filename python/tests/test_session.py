# A scenario session stepped to a time, against `seastate components --scenario --at`.
import numpy as np
import pytest

import seastate
from conftest import SOURCE, assert_components_match_cli, cli_error, cli_json

SCENARIO = "data/scenarios/moderate-to-rough.json"


@pytest.mark.parametrize("at", [0.0, 14.3])
def test_live_components_agree_with_the_cli(at):
    session = seastate.Session(str(SOURCE / SCENARIO), max_step=0.1)
    session.advance_to(at)
    assert session.time == at
    cli = cli_json("components", "--scenario", SCENARIO, "--at", repr(at), "--dt", "0.1",
                   "--format", "json")
    sea = session.sea()
    assert len(sea) == len(cli["components"]) > 0
    np.testing.assert_array_equal(session.ids, [c["id"] for c in cli["components"]])
    assert_components_match_cli(sea, cli["components"])
    np.testing.assert_allclose(session.target, [c["target"] for c in cli["components"]],
                               rtol=1e-12, atol=0)
    assert session.hs == pytest.approx(cli["hs_components"], rel=1e-12)
    assert session.hs_target == pytest.approx(cli["hs_target"], rel=1e-12)
    assert sea.sea_state_class == cli["class"]


def test_the_sea_grows_toward_the_new_wind_and_a_hand_set_wind_applies():
    session = seastate.Session(str(SOURCE / SCENARIO))
    session.advance_to(9.0)
    before = session.hs
    session.advance_to(40.0)
    assert session.hs > before and session.hs <= session.hs_target * (1 + 1e-12)
    session.set_wind(5.0, 90.0)
    session.advance_to(41.0)
    assert session.sea().direction == pytest.approx(90.0)


def test_bad_sessions_raise():
    with pytest.raises(ValueError) as error:
        seastate.Session(str(SOURCE / "data/scenarios/no-such.json"))
    assert str(error.value) == cli_error("components", "--scenario",
                                         str(SOURCE / "data/scenarios/no-such.json"))
    session = seastate.Session(str(SOURCE / SCENARIO))
    session.advance_to(2.0)
    with pytest.raises(ValueError):
        session.advance_to(1.0)
    with pytest.raises(ValueError):
        seastate.Session(str(SOURCE / SCENARIO), max_step=0.0)
