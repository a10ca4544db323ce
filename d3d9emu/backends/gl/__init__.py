"""The GL backend: GLSL from the shader key on a headless moderngl context."""

from .backend import GLBackend, shared_backend

__all__ = ["GLBackend", "shared_backend"]
