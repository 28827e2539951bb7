"""The panels of one browser tab, each a module built on the tab's Session.

A panel is built inside the GUI container that is current when it is constructed,
takes the owning :class:`explorer.view.TabView` for what every panel shares (``session``,
``client``, ``guard`` for callbacks, ``notify``, ``request_redraw``, ``gui_lock``,
``tyre_changed``) and refreshes itself from the session's state:

- ``refresh()`` (where present): the tyre or its model changed (GUI structure);
- ``draw_text(state, curves)`` (where present): text that follows the drawn curves.

TabView (explorer/view.py) is the wiring: it builds the panels, schedules redraws and
calls these hooks; the panels never call each other directly.
"""
