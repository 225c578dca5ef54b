"""``python -m robokin``: the console script's ``main()``, without the current folder on sys.path.

``-m`` puts the current folder first on ``sys.path``; robokin checks other people's folders, so
what it imports from here on (its dependencies, plugins' metadata) must not come from there. What
Python imported before this module ran came from there already: run ``robokin`` (the console
script) or ``python -P -m robokin`` in a folder you do not trust.
"""

import sys

from ._plugins import drop_working_folder_from_path

drop_working_folder_from_path(sys.path)

from .cli.app import main  # noqa: E402 - after sys.path is cleaned

main()
