# Type stubs of the meshbrep module (python/meshbrep_py.cpp). tests/py/test_stubs.py checks that
# they name exactly what the module has, with the same parameters.
from typing import Any, Callable, Dict, List, Optional, Tuple

import numpy as np

__version__: str
OUTSIDE: int  # -1: the outside, in every tag and region array

class IoError(OSError): ...
class FileNotFound(IoError, FileNotFoundError): ...
class InvalidInput(ValueError): ...
class TetgenError(RuntimeError): ...
class RemeshError(RuntimeError):
    problems: List[str]

class Mesh:
    points: np.ndarray
    cells: List[Tuple[str, np.ndarray]]
    cell_data: Dict[str, List[np.ndarray]]
    point_data: Dict[str, np.ndarray]
    field_data: Dict[str, np.ndarray]
    kind: str
    format: str
    notes: List[str]
    def __init__(self, points: Any, cells: Any, cell_data: Any = None, point_data: Any = None,
                 field_data: Any = None) -> None: ...
    @staticmethod
    def from_meshio(mesh: Any) -> "Mesh": ...
    def to_meshio(self) -> Any: ...
    def write(self, path: str, msh_version: str = "4.1", temperature: str = "") -> List[str]: ...

class Brep:
    summary: Dict[str, int]
    points: np.ndarray
    triangles: np.ndarray
    triangle_face: np.ndarray
    triangle_polygon: np.ndarray
    order: str
    face_regions: np.ndarray
    face_tags: np.ndarray
    face_surface_tag: np.ndarray
    edge_ends: np.ndarray
    vertex_mesh_vertex: np.ndarray
    edge_chains: Tuple[np.ndarray, np.ndarray]
    loop_uses: Tuple[np.ndarray, np.ndarray]
    face_loops: Tuple[np.ndarray, np.ndarray]
    shell_uses: Tuple[np.ndarray, np.ndarray]
    shell_region: np.ndarray
    shell_checks: List[Dict[str, Any]]
    region_tag: np.ndarray
    region_volume: np.ndarray
    region_shells: Tuple[np.ndarray, np.ndarray]
    shells_ok: bool
    verify_ok: bool
    problems: List[str]
    notes: List[str]
    def faces_between(self, a: int, b: int) -> List[int]: ...
    def to_meshio(self) -> Any: ...

def read(path: str, format: str = "", region_array: str = "") -> Mesh: ...
def extract(mesh: Any, tag: str = "", crease: float = 30.0, corner: float = 45.0, order: str = "auto",
            log: Optional[Callable[[str, str], None]] = None) -> Brep: ...
def remesh(mesh: Any, tag: str = "", crease: float = 30.0, corner: float = 45.0, quality: float = 0.0,
           max_volume: float = 0.0, refine_surface: bool = False, tetgen: str = "", carry_surface_tags: bool = True,
           order: str = "auto", max_tets: int = 0, log: Optional[Callable[[str, str], None]] = None,
           size: Any = None, surface: str = "", features_from: Any = None,
           region_max_volume: Dict[int, float] = {}, only_regions: List[int] = [], skip_regions: List[int] = [],
           min_dihedral: float = 10.0, region_size: Dict[int, float] = {}, hausdorff: float = 0.0,
           gradation: float = 2.0, volume_sizing: bool = True, keep_volumes: bool = True,
           size_field: str = "", fields: Optional[List[str]] = None, transfer: str = "average") -> Mesh: ...
def write(mesh: Any, path: str, tag: str = "", msh_version: str = "4.1", temperature: str = "") -> List[str]: ...
