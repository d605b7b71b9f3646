"""aabb_publisher's body model read again without a restart (a tool changed, a tool changer's new
robot_description): on a call, and when the description's text changes. ROS-free: the node feeds it
the parameter's text. The new model is built on the caller's thread, off the publishing loop, and
handed over whole; a description that cannot be read keeps the model in use."""
import threading

from .urdf_model import UrdfError


class ModelReloader:
    """build(text) -> a model, or UrdfError; use(model) swaps it in. text: the description of the
    model in use."""

    def __init__(self, text, build, use):
        self.text, self.build, self.use = text, build, use
        self.refused = None  # the last text that could not be read: not tried again until it changes
        self.lock = threading.Lock()  # a call and the watch may come at once

    def reload(self, text):
        """Reads `text` whatever it is (the service). (success, what happened: one line)."""
        with self.lock:
            return self._reload(text)

    def changed(self, text):
        """Reads `text` when it differs from the model's and from the last refused one (the watch).
        None when it is the same; else as reload."""
        with self.lock:
            if text == self.text or text == self.refused:
                return None
            return self._reload(text)

    def _reload(self, text):
        if text is None:
            self.refused = None
            return False, "no robot_description parameter is set; kept the model in use"
        try:
            model = self.build(text)
        except UrdfError as exc:
            self.refused = text
            return False, "the new robot_description cannot be used (%s); kept the model in use" % exc
        self.use(model)
        self.text, self.refused = text, None
        return True, "reloaded the robot model: %d frames%s" % (
            len(model.frames), "" if model.shapes is None else ", %d collision shapes" % len(model.shapes))
