"""Several ``pnmp`` commands in turn in one new interpreter (typer's CliRunner), for a test that needs a
process of its own (another ``PYTHONPATH``, a copy of the package) but not one per command: each command
pays the stages' imports once. The commands are a JSON list of argument lists on stdin; the outcomes, one
``[exit code, stdout, stderr]`` per command, are the JSON of the last line of stdout."""

import json
import sys

from typer.testing import CliRunner

from pnmp_app.cli import app


def main() -> None:
    outcomes = []
    for args in json.loads(sys.stdin.read()):
        result = CliRunner().invoke(app, args)
        outcomes.append([result.exit_code, result.stdout, result.stderr])
    print("\n" + json.dumps(outcomes))


if __name__ == "__main__":
    main()
