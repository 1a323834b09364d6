#!/usr/bin/env python3
"""Print the pinned set of every distribution in this interpreter (requirements.lock)."""

import importlib.metadata as md

lines = sorted(
    {
        f"{d.metadata['Name']}=={d.version}"
        for d in md.distributions()
        if str(getattr(d, '_path', '')).endswith('.dist-info')
        and d.metadata['Name'].lower() != 'pip'
    },
    key=str.lower,
)
print('# Full pinned set: every distribution of a venv built from requirements.txt.')
print('# Used as pip constraints by scripts/bootstrap.sh; regenerate with `make lock`.')
print('\n'.join(lines))
