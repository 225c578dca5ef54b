"""The scene folder (reframe, toggles, meshes not drawn) and the findings folder of ``--check``."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .findings import Placed
    from .viewer import Viewer

__all__ = ["ScenePanel", "FindingsPanel"]

_TOGGLES = (("visual", "Visual meshes"), ("collision", "Collision geometry"), ("frames", "Link frames"),
            ("axes", "Joint axes"), ("skeleton", "Skeleton"))
_LETTER = {"error": "E", "warning": "W", "info": "I"}


class ScenePanel:
    """Reframe, what is shown, and the meshes that are not drawn as themselves."""

    def __init__(self, gui: Any, viewer: Viewer, shown: dict[str, bool]) -> None:
        self.viewer = viewer
        scene = viewer.scene
        with gui.add_folder("Scene"):
            self.info = gui.add_markdown(viewer.describe())
            self.reframe = gui.add_button("Reframe", hint="point the camera at the whole robot")
            self.reframe.on_click(lambda event: viewer.frame(event.client))
            self.toggles = {}
            for group, label in _TOGGLES:
                box = gui.add_checkbox(label, shown.get(group, scene.visible(group)))
                box.on_update(lambda _e, group=group, box=box: viewer.show(group, bool(box.value)))
                self.toggles[group] = box
            self.extra = {}
            if viewer.inertia is not None and viewer.inertia.boxes:
                for key, label in (("inertia", "Inertia boxes"), ("com", "Centres of mass")):
                    box = gui.add_checkbox(label, shown.get(key, False), hint=viewer.inertia.summary())
                    box.on_update(lambda _e, key=key, box=box: viewer.show(key, bool(box.value)))
                    self.extra[key] = box
            if viewer.voxels is not None:
                box = gui.add_checkbox("Workspace voxels", shown.get("workspace", True))
                box.on_update(lambda _e, box=box: viewer.show("workspace", bool(box.value)))
                self.extra["workspace"] = box
                gui.add_markdown(viewer.voxels.summary())
            if viewer.ghost is not None:
                box = gui.add_checkbox("Ghost of B", shown.get("ghost", True))
                box.on_update(lambda _e, box=box: viewer.show("ghost", bool(box.value)))
                self.extra["ghost"] = box
                gui.add_markdown(viewer.ghost.summary())
            self.notice = gui.add_markdown("", visible=False)
        problems = viewer.mesh_problems
        if problems:
            with gui.add_folder(f"Meshes not drawn ({len(problems)})", expand_by_default=False):
                self.missing = gui.add_markdown(_problems_text(problems))

    def shown(self) -> dict[str, bool]:
        """What the checkboxes show now (kept across a reload)."""
        return {k: bool(b.value) for k, b in {**self.toggles, **self.extra}.items()}

    def say(self, text: str) -> None:
        self.notice.content = text
        self.notice.visible = bool(text)


def _problems_text(problems: list[Any]) -> str:
    """The meshes not drawn as themselves, one line per reason."""
    groups: dict[tuple[str, str | None], list[str]] = {}
    for p in problems:
        groups.setdefault((p.reason, p.drawn_as), []).append(f"{p.link} ({p.group})")
    rows = []
    for (reason, drawn_as), where in groups.items():
        shown = ", ".join(where[:8]) + (f" and {len(where) - 8} more" if len(where) > 8 else "")
        rows.append(f"- {len(where)}: {reason}; " + (f"drawn as the {drawn_as}" if drawn_as else "left out")
                    + f". {shown}")
    return f"**Meshes not drawn as themselves ({len(problems)})**\n\n" + "\n".join(rows)


class FindingsPanel:
    """``--check``: the counts, a button per finding (a click selects its link) and its message."""

    def __init__(self, gui: Any, viewer: Viewer, placed: list[Placed]) -> None:
        self.viewer, self.placed = viewer, placed
        counts = {s: sum(1 for p in placed if p.diagnostic.severity == s) for s in ("error", "warning", "info")}
        with gui.add_folder("Findings"):
            gui.add_markdown(f"robokin check: {counts['error']} errors, {counts['warning']} warnings, "
                             f"{counts['info']} infos; links with errors red, with warnings orange")
            self.colour = gui.add_checkbox("Colour the links", True)
            self.colour.on_update(lambda _e: viewer.tint_findings(bool(self.colour.value)))
            self.message = gui.add_markdown("", visible=False)
            self.buttons = []
            for k, p in enumerate(placed[:200]):
                d = p.diagnostic
                where = f"{p.kind} {p.name}" if p.name else "the file"
                button = gui.add_button(f"{_LETTER.get(d.severity, '?')} {d.code} {where}", hint=d.message,
                                        color="red" if d.severity == "error" else "orange" if d.severity == "warning"
                                        else "gray")
                button.on_click(lambda _e, k=k: self.show(k))
                self.buttons.append(button)

    def show(self, k: int) -> None:
        """Select finding ``k``'s link (if it has one) and show its message."""
        p = self.placed[k]
        d = p.diagnostic
        self.message.content = f"**{d.code} {d.name}** ({d.severity}), line {d.line}: {d.message}"
        self.message.visible = True
        if p.link is not None:
            self.viewer.select(p.link)
