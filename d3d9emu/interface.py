"""What every D3D9 interface object shares: failures named after the interface and the method, the check
that the object is alive, and the HRESULTs returned instead of raised on an ``errors="return"`` device.

A method decorated with ``d3d_method`` raises ``fail("...")`` for a bad call; the decorator turns it into
``D3DError(hr, "IDirect3DDevice9::SetLight: ...")``, so argument checks need not know which method runs them.
``d3dx_function`` does the same for the D3DX functions ("D3DXCreateSphere: ..."), whose error mode is their
device's.
"""

from __future__ import annotations

import functools
import threading
from collections.abc import Callable
from typing import Any, ClassVar, TypeVar

from .constants import D3DERR_INVALIDCALL, HRESULT
from .errors import D3DError

F = TypeVar("F", bound=Callable[..., Any])


class CallFailure(D3DError):
    """A failed check inside a D3D method, not yet named after the method (``d3d_method`` names it)."""

    def __init__(self, message: str, hr: int = D3DERR_INVALIDCALL) -> None:
        super().__init__(hr, message)
        self.detail = message


def fail(message: str, hr: int = D3DERR_INVALIDCALL) -> CallFailure:
    """The failure of the running D3D method: ``raise fail("pLight is NULL")``."""
    return CallFailure(message, hr)


def as_hresult(error: D3DError) -> Any:
    """The HRESULT of a failure, as the HRESULT enum where it has a name."""
    return HRESULT(error.hr) if error.hr in HRESULT._value2member_map_ else error.hr


class D3DObject:
    """The base of IDirect3D9, IDirect3DDevice9, the resources and ID3DXMesh.

    ``owner``: the object that created this one; an object shares its owner's error mode and its call
    lock. ``serialized``: D3DCREATE_MULTITHREADED, every D3D call on the device and on what it made runs
    under one lock.
    """

    _interface: ClassVar[str] = "IUnknown"
    _released_message: ClassVar[str] = "the object was released"

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if cls.__name__.startswith(("IDirect3D", "ID3DX")):
            cls._interface = cls.__name__

    def __init__(
        self, owner: D3DObject | None = None, return_hresults: bool = False, serialized: bool = False
    ) -> None:
        self._released = False
        self._return_hresults = owner._return_hresults if owner is not None else return_hresults
        if owner is not None:
            self._call_lock = owner._call_lock
        else:
            self._call_lock = threading.RLock() if serialized else None

    @property
    def serializes_calls(self) -> bool:
        """Beyond D3D9: whether D3D calls run one at a time (the device was created with
        D3DCREATE_MULTITHREADED)."""
        return self._call_lock is not None

    @property
    def interface_name(self) -> str:
        """The D3D interface the object implements: "IDirect3DDevice9", "ID3DXMesh", ..."""
        return self._interface

    @property
    def is_released(self) -> bool:
        """Beyond D3D9: whether Release took the last reference (every method but Release then fails)."""
        return self._released

    def check_alive(self) -> None:
        """Fails the running D3D method (of whichever object) when this object, an argument of it, was
        released."""
        if self._released:
            raise CallFailure(f"the {self._interface} was released")


class ReferenceCounted(D3DObject):
    """An object made with one reference (``_refs``): the Release that takes the last one releases it, and
    ``_destroy`` frees what it holds; Releases beyond it change nothing."""

    _refs: int

    def AddRef(self) -> int:
        """ULONG AddRef()"""
        self._refs += 1
        return self._refs

    def Release(self) -> int:
        """ULONG Release()"""
        if self._refs > 0:
            self._refs -= 1
            if self._refs == 0:
                self._released = True
                self._destroy()
        return self._refs

    def _destroy(self) -> None:
        pass


def name_failure(obj: D3DObject, method: str, failure: CallFailure) -> D3DError:
    """``failure`` as the D3DError of ``obj``'s ``method``: "IDirect3DDevice9::SetLight: ..."."""
    return D3DError(failure.hr, f"{obj._interface}::{method}: {failure.detail}")


def d3d_method(func: F) -> F:
    """Names failures after the interface and the method, checks the object is alive first, and returns
    the HRESULT instead of raising on an ``errors="return"`` device."""
    name = func.__name__

    @functools.wraps(func)
    def method(self: D3DObject, *args: Any, **kwargs: Any) -> Any:
        try:
            if self._released:
                raise CallFailure(self._released_message)
            lock = self._call_lock
            if lock is None:
                return func(self, *args, **kwargs)
            with lock:
                return func(self, *args, **kwargs)
        except CallFailure as failure:
            error = name_failure(self, name, failure)
            if self._return_hresults:
                return as_hresult(error)
            raise error from None
        except D3DError as error:
            if self._return_hresults:
                return as_hresult(error)
            raise

    return method  # type: ignore[return-value]


def d3dx_function(func: F) -> F:
    """A D3DX function (``HRESULT D3DXCreateSphere(LPDIRECT3DDEVICE9 pDevice, ...)``): names failures after
    the function, and returns the HRESULT instead of raising when the first D3D object among its
    arguments (its device or surface) belongs to an ``errors="return"`` device."""
    name = func.__name__

    @functools.wraps(func)
    def function(*args: Any, **kwargs: Any) -> Any:
        try:
            return func(*args, **kwargs)
        except D3DError as error:
            if isinstance(error, CallFailure):
                error = D3DError(error.hr, f"{name}: {error.detail}")
            owner = next((a for a in (*args, *kwargs.values()) if isinstance(a, D3DObject)), None)
            if owner is not None and owner._return_hresults:
                return as_hresult(error)
            raise error from None

    return function  # type: ignore[return-value]
