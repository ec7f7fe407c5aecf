"""The collaborative model as one more voter of the container choice: a user's predicted ratings."""

from __future__ import annotations

import numpy as np

from tidyplan.preferences.experts.grounding import Grounding
from tidyplan.preferences.ratings import pair_key


class CollaborativeVoter:
    """rho(a, b) = the model's predicted rating of the pair for the user the `probes` reveal (the user's
    bias and factors fitted on the probes the model knows; an average user when there are none),
    NaN for a pair nobody rated. Predictions, never the probes themselves, so that a leave-one-out
    over the arrangement does not see the held-out object's own probes. Same interface as Expert
    where the container choice uses it: name, ground, similarity_matrix."""

    name = "collaborative"

    def __init__(self, model, probes):
        self.model = model
        self.known_objects = set(model.objects_)
        known, _ = model.split_known(probes)
        if known:
            self.bias, self.factors = model.fit_new_user(known)
        else:
            self.bias, self.factors = 0.0, np.zeros(model.pair_factors_.shape[1])

    def ground(self, obj: str) -> Grounding:
        if obj in self.known_objects:
            return Grounding(obj, (0,), obj, "rated")
        return Grounding(obj, (), reason=f"nobody rated {obj!r}")

    def similarity_matrix(self, objects: list[str], needed=None) -> np.ndarray:
        """Predicted ratings for every pair of `objects` the model knows (NaN elsewhere; diagonal 1)."""
        n = len(objects)
        S = np.full((n, n), np.nan)
        idx = [i for i, o in enumerate(objects) if o in self.known_objects]
        for i in idx:
            S[i, i] = 1.0
        pairs = [(i, j) for a, i in enumerate(idx) for j in idx[a + 1:]
                 if self.model.knows(pair_key(objects[i], objects[j]))]
        if pairs:
            rows = self.model.pair_rows([(objects[i], objects[j]) for i, j in pairs])
            pred = self.model._predict_rows(rows, self.bias, self.factors, True)
            for (i, j), v in zip(pairs, pred):
                S[i, j] = S[j, i] = float(v)
        return S
