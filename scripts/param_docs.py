#!/usr/bin/env python3
"""The parameter tables of docs/parameters.md, written from the nodes' schemas (pam_common.schema).

    python scripts/param_docs.py           # rewrite the tables in docs/parameters.md
    python scripts/param_docs.py --check   # exit 1 if docs/parameters.md is out of date

Each table stands between ``<!-- params:NODE -->`` and ``<!-- /params:NODE -->``.
"""

import re
import sys
from pathlib import Path

README = Path(__file__).resolve().parents[1] / 'docs' / 'parameters.md'


def schemas():
    from pam_controller.calibration.node import CALIBRATE_SCHEMA
    from pam_controller.schema import CONTROLLER_SCHEMA
    from pam_driver.schema import DRIVER_SCHEMA
    from pam_experiments.schema import RUNNER_SCHEMA, TRACKING_RUNNER_SCHEMA
    from pam_recording.schema import RECORDER_SCHEMA
    from pam_sim.schema import sim_schema

    return {
        s.node: s
        for s in (
            sim_schema(),
            CONTROLLER_SCHEMA,
            DRIVER_SCHEMA,
            RECORDER_SCHEMA,
            RUNNER_SCHEMA,
            TRACKING_RUNNER_SCHEMA,
            CALIBRATE_SCHEMA,
        )
    }


def render(text: str) -> str:
    for name, schema in schemas().items():
        pattern = re.compile(rf'(<!-- params:{name} -->\n).*?(<!-- /params:{name} -->)', re.S)
        if not pattern.search(text):
            raise SystemExit(
                f'param_docs: docs/parameters.md has no <!-- params:{name} --> section'
            )
        text = pattern.sub(lambda m, s=schema: m.group(1) + s.markdown() + '\n' + m.group(2), text)
    return text


def main(argv):
    text = README.read_text()
    new = render(text)
    if '--check' in argv:
        if new != text:
            print('docs/parameters.md is out of date: run python scripts/param_docs.py')
            return 1
        return 0
    README.write_text(new)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
