"""The GL backend: GLSL from the shader key on a headless moderngl context."""

from .backend import GLBackend

__all__ = ["GLBackend"]
