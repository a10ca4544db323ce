/* Mesh probe for a real Direct3D 9 with D3DX: loads each .x file named on the command line with
 * D3DXLoadMeshFromX (D3DXMESH_MANAGED) and prints what D3DX made of it: the HRESULT, FVF, declaration,
 * vertex, index and attribute buffers, attribute table, adjacency and materials (floats as their bits, in
 * hex). Then a few D3DXCreateMesh*, D3DXComputeNormals, DrawSubset and CloneMeshFVF checks ("special").
 * Built and run by tests/oracle/capture_mesh.py; its output is tests/oracle/mesh_probe.txt, read by
 * tests/test_xfile.py and tests/test_mesh.py. */
#include <windows.h>
#include <d3d9.h>
#include <d3dx9.h>
#include <stdio.h>
#include <string.h>

static IDirect3D9 *d3d;
static IDirect3DDevice9 *dev;

static DWORD bits(float f) { DWORD d; memcpy(&d, &f, 4); return d; }

static void hexdump(const char *key, const void *data, DWORD count, DWORD size) {
  DWORD i;
  printf("%s", key);
  for (i = 0; i < count; i++) {
    if (size == 2) printf(" %04x", ((const WORD *)data)[i]);
    else printf(" %08lx", (unsigned long)((const DWORD *)data)[i]);
  }
  printf("\n");
}

static void color(const char *key, D3DCOLORVALUE c) {
  printf(" %s %08lx %08lx %08lx %08lx", key, bits(c.r), bits(c.g), bits(c.b), bits(c.a));
}

static void dump_mesh(ID3DXMesh *mesh) {
  DWORD nv = mesh->lpVtbl->GetNumVertices(mesh), nf = mesh->lpVtbl->GetNumFaces(mesh);
  DWORD bpv = mesh->lpVtbl->GetNumBytesPerVertex(mesh), options = mesh->lpVtbl->GetOptions(mesh);
  D3DVERTEXELEMENT9 decl[MAX_FVF_DECL_SIZE];
  D3DXATTRIBUTERANGE table[64];
  DWORD ntable = 0, i;
  void *p;
  printf("fvf %08lx\nbytes_per_vertex %lu\nnum_vertices %lu\nnum_faces %lu\noptions %08lx\n",
         (unsigned long)mesh->lpVtbl->GetFVF(mesh), (unsigned long)bpv, (unsigned long)nv,
         (unsigned long)nf, (unsigned long)options);
  if (SUCCEEDED(mesh->lpVtbl->GetDeclaration(mesh, decl))) {
    printf("declaration");
    for (i = 0; decl[i].Stream != 0xff; i++)
      printf(" %u,%u,%u,%u,%u,%u", decl[i].Stream, decl[i].Offset, decl[i].Type, decl[i].Method,
             decl[i].Usage, decl[i].UsageIndex);
    printf("\n");
  }
  if (SUCCEEDED(mesh->lpVtbl->LockVertexBuffer(mesh, D3DLOCK_READONLY, &p))) {
    hexdump("vertices", p, nv * bpv / 4, 4);
    mesh->lpVtbl->UnlockVertexBuffer(mesh);
  }
  if (SUCCEEDED(mesh->lpVtbl->LockIndexBuffer(mesh, D3DLOCK_READONLY, &p))) {
    if (options & D3DXMESH_32BIT) hexdump("indices", p, nf * 3, 4);
    else hexdump("indices", p, nf * 3, 2);
    mesh->lpVtbl->UnlockIndexBuffer(mesh);
  }
  if (SUCCEEDED(mesh->lpVtbl->LockAttributeBuffer(mesh, D3DLOCK_READONLY, (DWORD **)&p))) {
    hexdump("attributes", p, nf, 4);
    mesh->lpVtbl->UnlockAttributeBuffer(mesh);
  }
  mesh->lpVtbl->GetAttributeTable(mesh, NULL, &ntable);
  printf("attribute_table %lu\n", (unsigned long)ntable);
  if (ntable <= 64) {
    mesh->lpVtbl->GetAttributeTable(mesh, table, &ntable);
    for (i = 0; i < ntable; i++)
      printf("range %lu %lu %lu %lu %lu\n", (unsigned long)table[i].AttribId, (unsigned long)table[i].FaceStart,
             (unsigned long)table[i].FaceCount, (unsigned long)table[i].VertexStart,
             (unsigned long)table[i].VertexCount);
  }
}

static void load(const char *path) {
  ID3DXMesh *mesh = NULL;
  ID3DXBuffer *adjacency = NULL, *materials = NULL;
  DWORD count = 0xdeadbeef, i;
  HRESULT hr = D3DXLoadMeshFromXA(path, D3DXMESH_MANAGED, dev, &adjacency, &materials, NULL, &count, &mesh);
  const char *name = strrchr(path, '\\');
  printf("file %s\nload_hr %08lx\n", name ? name + 1 : path, (unsigned long)hr);
  if (FAILED(hr)) { printf("end\n"); fflush(stdout); return; }
  dump_mesh(mesh);
  if (adjacency) {
    hexdump("adjacency", adjacency->lpVtbl->GetBufferPointer(adjacency),
            adjacency->lpVtbl->GetBufferSize(adjacency) / 4, 4);
    adjacency->lpVtbl->Release(adjacency);
  }
  printf("num_materials %lu\n", (unsigned long)count);
  if (materials) {
    D3DXMATERIAL *m = materials->lpVtbl->GetBufferPointer(materials);
    for (i = 0; i < count; i++) {
      printf("material %lu", (unsigned long)i);
      color("diffuse", m[i].MatD3D.Diffuse);
      color("ambient", m[i].MatD3D.Ambient);
      color("specular", m[i].MatD3D.Specular);
      color("emissive", m[i].MatD3D.Emissive);
      printf(" power %08lx texture %s\n", bits(m[i].MatD3D.Power),
             m[i].pTextureFilename ? m[i].pTextureFilename : "(null)");
    }
    materials->lpVtbl->Release(materials);
  }
  mesh->lpVtbl->Release(mesh);
  printf("end\n");
  fflush(stdout);
}

/* A 2x1 grid of quads (six vertices, four faces) as D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1, with the
 * attributes 1, 0, 1, 0 and positions bent out of plane so that normals differ. */
static const float grid[6][3] = {{0, 0, 0}, {1, 0, 0.5f}, {2, 0, 0}, {0, 1, 0}, {1, 1, 1}, {2, 1, 0.25f}};
static const WORD grid_faces[12] = {0, 3, 1, 1, 3, 4, 1, 4, 2, 2, 4, 5};
static const DWORD grid_attributes[4] = {1, 0, 1, 0};

static ID3DXMesh *grid_mesh(DWORD fvf) {
  ID3DXMesh *mesh = NULL;
  DWORD stride, i;
  BYTE *v;
  WORD *ix;
  DWORD *attr;
  HRESULT hr = D3DXCreateMeshFVF(4, 6, D3DXMESH_MANAGED, fvf, dev, &mesh);
  printf("special create_mesh_fvf_%08lx %08lx\n", (unsigned long)fvf, (unsigned long)hr);
  if (FAILED(hr)) return NULL;
  stride = mesh->lpVtbl->GetNumBytesPerVertex(mesh);
  mesh->lpVtbl->LockVertexBuffer(mesh, 0, (void **)&v);
  memset(v, 0, stride * 6);
  for (i = 0; i < 6; i++) {
    memcpy(v + i * stride, grid[i], 12);
    if (fvf & D3DFVF_TEX1) {
      float uv[2] = {grid[i][0] / 2, grid[i][1]};
      memcpy(v + i * stride + stride - 8, uv, 8);
    }
  }
  mesh->lpVtbl->UnlockVertexBuffer(mesh);
  mesh->lpVtbl->LockIndexBuffer(mesh, 0, (void **)&ix);
  memcpy(ix, grid_faces, sizeof(grid_faces));
  mesh->lpVtbl->UnlockIndexBuffer(mesh);
  mesh->lpVtbl->LockAttributeBuffer(mesh, 0, &attr);
  memcpy(attr, grid_attributes, sizeof(grid_attributes));
  mesh->lpVtbl->UnlockAttributeBuffer(mesh);
  return mesh;
}

static void special(void) {
  ID3DXMesh *mesh, *clone = NULL;
  D3DVERTEXELEMENT9 decl[] = {
    {0, 0, D3DDECLTYPE_FLOAT3, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_POSITION, 0},
    {0, 12, D3DDECLTYPE_FLOAT3, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_NORMAL, 0},
    {0, 24, D3DDECLTYPE_D3DCOLOR, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_COLOR, 0},
    {0, 28, D3DDECLTYPE_FLOAT2, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_TEXCOORD, 0},
    D3DDECL_END()};
  DWORD adjacency[12];
  HRESULT hr;

  printf("file special\n");
  mesh = grid_mesh(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1);
  printf("special fresh\n");
  dump_mesh(mesh);
  hr = D3DXComputeNormals((ID3DXBaseMesh *)mesh, NULL);
  printf("special compute_normals %08lx\n", (unsigned long)hr);
  dump_mesh(mesh);
  hr = mesh->lpVtbl->GenerateAdjacency(mesh, 0.0f, adjacency);
  printf("special generate_adjacency %08lx\n", (unsigned long)hr);
  hexdump("adjacency", adjacency, 12, 4);
  hr = mesh->lpVtbl->CloneMeshFVF(mesh, D3DXMESH_MANAGED | D3DXMESH_32BIT, D3DFVF_XYZ | D3DFVF_DIFFUSE, dev, &clone);
  printf("special clone_fvf %08lx\n", (unsigned long)hr);
  if (SUCCEEDED(hr)) { dump_mesh(clone); clone->lpVtbl->Release(clone); }
  hr = mesh->lpVtbl->OptimizeInplace(mesh, D3DXMESHOPT_ATTRSORT, adjacency, NULL, NULL, NULL);
  printf("special optimize_attrsort %08lx\n", (unsigned long)hr);
  dump_mesh(mesh);
  {
    DWORD *attr, n = 0;
    mesh->lpVtbl->LockAttributeBuffer(mesh, 0, &attr);
    mesh->lpVtbl->UnlockAttributeBuffer(mesh);
    mesh->lpVtbl->GetAttributeTable(mesh, NULL, &n);
    printf("special attribute_table_after_attribute_lock %lu\n", (unsigned long)n);
    mesh->lpVtbl->LockAttributeBuffer(mesh, D3DLOCK_READONLY, &attr);
    mesh->lpVtbl->UnlockAttributeBuffer(mesh);
    mesh->lpVtbl->GetAttributeTable(mesh, NULL, &n);
    printf("special attribute_table_after_readonly_attribute_lock %lu\n", (unsigned long)n);
  }
  mesh->lpVtbl->Release(mesh);

  mesh = grid_mesh(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1);
  {
    DWORD n = 0;
    IDirect3DDevice9_BeginScene(dev);
    hr = mesh->lpVtbl->DrawSubset(mesh, 1);
    IDirect3DDevice9_EndScene(dev);
    mesh->lpVtbl->GetAttributeTable(mesh, NULL, &n);
    printf("special drawsubset_unsorted %08lx\n", (unsigned long)hr);
    printf("special attribute_table_after_drawsubset %lu\n", (unsigned long)n);
  }
  mesh->lpVtbl->Release(mesh);

  mesh = grid_mesh(D3DFVF_XYZ);
  if (mesh) {
    hr = D3DXComputeNormals((ID3DXBaseMesh *)mesh, NULL);
    printf("special compute_normals_without_normal %08lx\n", (unsigned long)hr);
    mesh->lpVtbl->Release(mesh);
  }
  mesh = NULL;
  hr = D3DXCreateMesh(2, 4, D3DXMESH_MANAGED, decl, dev, &mesh);
  printf("special create_mesh_decl %08lx\n", (unsigned long)hr);
  if (SUCCEEDED(hr)) { dump_mesh(mesh); mesh->lpVtbl->Release(mesh); }
  mesh = NULL;
  hr = D3DXCreateMeshFVF(0, 4, D3DXMESH_MANAGED, D3DFVF_XYZ, dev, &mesh);
  printf("special create_mesh_fvf_zero_faces %08lx\n", (unsigned long)hr);
  if (SUCCEEDED(hr)) mesh->lpVtbl->Release(mesh);
  mesh = NULL;
  hr = D3DXCreateMeshFVF(2, 0, D3DXMESH_MANAGED, D3DFVF_XYZ, dev, &mesh);
  printf("special create_mesh_fvf_zero_vertices %08lx\n", (unsigned long)hr);
  if (SUCCEEDED(hr)) mesh->lpVtbl->Release(mesh);
  mesh = NULL;
  hr = D3DXCreateMeshFVF(2, 4, D3DXMESH_MANAGED, D3DFVF_XYZ, NULL, &mesh);
  printf("special create_mesh_fvf_null_device %08lx\n", (unsigned long)hr);
  hr = D3DXCreateMeshFVF(2, 70000, D3DXMESH_MANAGED, D3DFVF_XYZ, dev, &mesh);
  printf("special create_mesh_fvf_70000_vertices_16bit %08lx\n", (unsigned long)hr);
  if (SUCCEEDED(hr)) mesh->lpVtbl->Release(mesh);
  printf("end\n");
  fflush(stdout);
}

int main(int argc, char **argv) {
  D3DPRESENT_PARAMETERS pp;
  WNDCLASSA wc;
  HWND window;
  int i;
  memset(&wc, 0, sizeof(wc));
  wc.lpfnWndProc = DefWindowProcA;
  wc.lpszClassName = "mesh_probe";
  RegisterClassA(&wc);
  window = CreateWindowA("mesh_probe", "mesh_probe", WS_OVERLAPPEDWINDOW, 0, 0, 64, 64, 0, 0, 0, 0);
  d3d = Direct3DCreate9(D3D_SDK_VERSION);
  memset(&pp, 0, sizeof(pp));
  pp.Windowed = TRUE;
  pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
  pp.BackBufferWidth = 64;
  pp.BackBufferHeight = 64;
  pp.BackBufferFormat = D3DFMT_X8R8G8B8;
  pp.hDeviceWindow = window;
  if (FAILED(IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev)))
    return 1;
  for (i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "special")) special();
    else load(argv[i]);
  }
  IDirect3DDevice9_Release(dev);
  IDirect3D9_Release(d3d);
  DestroyWindow(window);
  return 0;
}
