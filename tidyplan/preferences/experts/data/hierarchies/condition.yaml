# SYNTHETIC attribute hierarchy: the state an object is in ("dirty sock", "empty bottle"), for
# people who put used things somewhere else than clean ones. Names without a state word are
# "unmarked" (the expert's default node).
name: condition
tree:
  condition:
    soiled: [dirty, used, sweaty, stained, muddy, greasy, smelly, soiled]
    spent: [empty, finished, expired, broken, crumpled, old, torn, dead]
    unmarked: [clean, new, fresh]
