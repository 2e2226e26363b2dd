import pytest

from plants.arm.sensors import MarkerParams, validate_markers


def test_default_markers_pass():
    validate_markers(MarkerParams(), "markers.robot1")


@pytest.mark.parametrize("change, message", [
    (dict(layout="ring"), r"markers.robot1.layout must be 'backbone' or 'muscles', got 'ring'"),
    (dict(count=0), "markers.robot1.count must be an integer >= 1, got 0"),
    (dict(rate_hz=0.0), "markers.robot1.rate_hz must be finite and > 0, got 0.0"),
    (dict(noise_mm=-1.0), "markers.robot1.noise_mm must be finite and >= 0, got -1.0"),
    (dict(latency_samples=1.5), "markers.robot1.latency_samples must be an integer >= 0"),
])
def test_bad_marker_settings_name_the_key(change, message):
    with pytest.raises(ValueError, match=message):
        validate_markers(MarkerParams(**change), "markers.robot1")
