"""The interface between the C printer (:mod:`sonine_gen.engine.printers.c_module`) and the
loader (:mod:`sonine_gen.runtime.compiled`): written once here, imported by both."""

#: name of the JSON scene description (inputs, outputs, roots) every C source exports
META_SYMBOL = "sonine_gen_meta"


def entry_point(scene_name: str) -> str:
    """Name of the C function of a scene: ``<scene>_evaluate``."""
    if not scene_name.isidentifier() or not scene_name.isascii():
        raise ValueError(f"scene name {scene_name!r} is not a C identifier")
    return f"{scene_name}_evaluate"
