# bpy.ops.rivulet.bake (docs/blender.md "Bake"): simulates the active plane's rain into its cache
# folder (AOV EXRs and VDBs, one a frame, over the scene's frame range). In the UI it is modal:
# one frame per timer tick, the window manager's progress counter and a status-bar report, Esc
# to cancel. Headless (bpy.app.background) or from a script it runs blocking. A rerun with the
# same settings reuses the cache.
import bpy

from . import backend, cache, preferences


def _check_object(obj):
    if obj is None or obj.type != "MESH":
        return "select a plane (mesh) object to rain on"
    if min(obj.dimensions.x, obj.dimensions.y) <= 0:
        return f"'{obj.name}' has no area (dimensions {tuple(obj.dimensions)})"
    return None


class RIVULET_OT_bake(bpy.types.Operator):
    """Simulate rain on the active plane into the cache folder (AOVs and VDBs)"""

    bl_idname = "rivulet.bake"
    bl_label = "Bake Rivulet"
    bl_options = {"REGISTER"}

    force: bpy.props.BoolProperty(name="Force", default=False,
                                  description="Bake again even when the cache matches")

    def _setup(self, context):
        obj = context.active_object
        problem = _check_object(obj)
        if problem:
            self.report({"ERROR"}, problem)
            return None
        job, _pane = cache.job_of(obj, context.scene)
        obj.rivulet.last_cache = job.folder
        if not self.force and job.is_cached():
            self.report({"INFO"}, f"Rivulet: reusing the bake in {job.folder}")
            return "CACHED"
        job.prepare()
        try:
            self._run = backend.start(job, preferences.get(context))
        except backend.BackendError as e:
            self.report({"ERROR"}, f"Rivulet: {e}")
            return None
        self._job = job
        self._done = 0
        return job

    def execute(self, context):
        job = self._setup(context)
        if job is None:
            return {"CANCELLED"}
        if job == "CACHED":
            return {"FINISHED"}
        try:
            while self._run.next_frame() is not None:
                self._done += 1
        except backend.BackendError as e:
            self.report({"ERROR"}, f"Rivulet: {e}")
            return {"CANCELLED"}
        job.finish()
        self.report({"INFO"}, f"Rivulet: baked {len(job.frames)} frames into {job.folder} "
                              f"({self._run.name})")
        return {"FINISHED"}

    def invoke(self, context, event):
        if bpy.app.background:
            return self.execute(context)
        job = self._setup(context)
        if job is None:
            return {"CANCELLED"}
        if job == "CACHED":
            return {"FINISHED"}
        wm = context.window_manager
        wm.progress_begin(0, len(job.frames))
        self._timer = wm.event_timer_add(0.05, window=context.window)
        wm.modal_handler_add(self)
        return {"RUNNING_MODAL"}

    def _end(self, context, message=None):
        wm = context.window_manager
        wm.event_timer_remove(self._timer)
        wm.progress_end()
        context.workspace.status_text_set(None)
        if message:
            self.report({"INFO"}, message)

    def modal(self, context, event):
        if event.type == "ESC":
            self._run.cancel()
            self._end(context, "Rivulet: bake cancelled")
            return {"CANCELLED"}
        if event.type != "TIMER":
            return {"PASS_THROUGH"}
        try:
            if isinstance(self._run, backend.ExecutableRun):
                frame = self._run.next_frame(block=False)
            else:
                frame = self._run.next_frame()
        except backend.BackendError as e:
            self._end(context)
            self.report({"ERROR"}, f"Rivulet: {e}")
            return {"CANCELLED"}
        if frame is None:
            self._job.finish()
            self._end(context, f"Rivulet: baked {len(self._job.frames)} frames")
            return {"FINISHED"}
        if frame >= 0:
            self._done += 1
            context.window_manager.progress_update(self._done)
            context.workspace.status_text_set(
                f"Rivulet: frame {frame} ({self._done}/{len(self._job.frames)}), Esc to cancel")
        return {"RUNNING_MODAL"}
