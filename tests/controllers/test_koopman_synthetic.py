import numpy as np


def test_chain_data_is_an_episode_of_held_steps():
    from controllers.koopman import Episode
    from controllers.koopman.synthetic import chain_data

    x, u, settled, step = chain_data(600, 5, 3, seed=1)
    episode = Episode(x, u, settled, step)
    assert episode.states.shape == (600, 5) and episode.inputs.shape == (600, 3)
    # Inputs are held for a second (60 samples) and settle in its last third.
    assert np.all(u[:60] == u[0]) and not np.all(u[60] == u[0])
    assert settled[40:60].all() and not settled[:40].any()
    assert np.array_equal(step[::60], np.arange(10))
    np.testing.assert_array_equal(chain_data(600, 5, 3, seed=1)[0], x)
