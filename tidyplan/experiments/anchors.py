"""The paper's reported figures (Abdo et al., section VI), quoted from its text and tables, as anchors."""

from __future__ import annotations

# Only numbers the paper states in words or tables; curves it shows only as figures are not guessed.
GROCERIES_SHARES = {"no": 0.479, "maybe": 0.292, "yes": 0.229}

GROCERIES_F = {  # mean F over no/maybe/yes vs P
    "CF": {8: 0.60, 20: 0.63},
    "CF-rand": {12: 0.60, 20: 0.63},
    "Baseline-I": {20: 0.45},
    "Baseline-II": {20: 0.45},
}
GROCERIES_ERROR = {  # mean absolute error of rounded predictions vs P
    "CF": {4: 0.24, 20: 0.18},
    "CF-rand": {4: 0.25, 20: 0.19},
    "Baseline-I": {4: 0.27, 20: 0.27},
    "Baseline-II": {4: 0.27, 20: 0.27},
}
GROCERIES_P12_CLASSES = {  # Fig. groceriesP12 table: precision / recall / F per class
    "Baseline-I": {"no": (0.71, 0.52, 0.60), "maybe": (0.34, 0.69, 0.46), "yes": (0.79, 0.19, 0.31)},
    "CF": {"no": (0.80, 0.72, 0.76), "maybe": (0.45, 0.63, 0.53), "yes": (0.72, 0.49, 0.58)},
}
GROCERIES_P12_ERRORS = {  # share of predictions with absolute error 0 / 0.5 / 1 at P=12
    "CF": {"0": 0.6462, "0.5": 0.3288, "1": 0.0249},
    "Baseline-I": {"0": 0.4978, "0.5": 0.4760, "1": 0.0262},
}

TOYS_F = {"CF": 0.98, "CF-rand": 0.98, "Baseline-I": 0.89, "Baseline-II": 0.89}  # mean over P
TOYS_SUCCESS = {  # share of participants whose boxes come back exactly, vs P
    "CF": {100: 0.55, 300: 0.80},
    "CF-rand": {300: 0.82},
    "Baseline-I": {300: 0.56},
    "Baseline-II": {300: 0.58},
}

K_SWEEP = ("RMSE on the known ratings falls as K grows; F-score on unknown ratings falls as K grows, "
           "most at small P (paper Fig. resultsGroceriesRMSE; no numbers in the text)")

NEW_USERS_ERROR_P12 = {750: 0.20, 1000: 0.20}  # CF-rand' and CF-rand both converge to 0.20
NEW_USERS = ("CF-rand' approaches batch CF-rand from >= 750 training users; with few training users "
             "CF-rand' is slightly better")

SHELVING_D = {  # mean arrangement error d vs O
    "CF-rand'": {1: 0.19, 10: 0.41},
    "Baseline-II": {1: 0.36, 10: 0.54},
}
SHELVING_F = {"CF-rand'": {1: 0.80, 10: 0.78}, "Baseline-II": {1: 0.77, 10: 0.77}}
SHELVING_NOTE = "Baseline-III (random shelf) has d > 0.72 for all O; Baseline-II beats CF-rand' for O > 11"
