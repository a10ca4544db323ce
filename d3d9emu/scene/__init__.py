"""Scene scripts: the token language of the oracle's player, written and played on d3d9emu.

The same script runs on real D3D9 (the oracle's player.exe, ``run_oracle``) and here (``play``),
which is how the golden images under tests/golden/ were captured and are checked.

- ``ops``: the language, one table (``OPS``) of commands, each with the call it stands for and how
  its arguments are written; the writer, the recorder and the player are built from it.
- ``script``: ``SceneScript`` (the text), ``ScriptDevice`` (an IDirect3DDevice9 that writes each call
  as a command) and ``script_d3dx`` (the D3DX shapes, for a ScriptDevice).
- ``player``: ``play``, the script on a d3d9emu device.
- ``oracle``: ``run_oracle``, the script on a real D3D9 (development only).
- ``kit``: building blocks of test scenes (materials and lights from tuples, grids, vertex data).
"""

from .ops import OPS, Op, dump_name
from .oracle import (
    DEFAULT_ORACLE_PLAYER,
    ORACLE_PLAYER_VAR,
    OracleError,
    OracleResult,
    oracle_dir,
    oracle_env,
    oracle_player,
    parse_calls,
    read_ppm,
    run_oracle,
    wine_command,
    wine_path,
)
from .player import PlayResult, play
from .script import SceneScript, ScriptDevice, ScriptMesh, script_d3dx

__all__ = [
    "DEFAULT_ORACLE_PLAYER",
    "OPS",
    "ORACLE_PLAYER_VAR",
    "Op",
    "OracleError",
    "OracleResult",
    "PlayResult",
    "SceneScript",
    "ScriptDevice",
    "ScriptMesh",
    "dump_name",
    "oracle_dir",
    "oracle_env",
    "oracle_player",
    "parse_calls",
    "play",
    "read_ppm",
    "run_oracle",
    "script_d3dx",
    "wine_command",
    "wine_path",
]
