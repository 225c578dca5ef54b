"""Analysis over a Robot: tree and summary data, workspace, manipulability maps."""
