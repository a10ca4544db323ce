/* D3DX probe for a real Direct3D 9: the HRESULTs of the D3DX shape constructors for bad arguments, what
 * ID3DXMesh::DrawSubset leaves set on the device (inside and outside a scene, for a subset the mesh has and
 * one it lacks), and D3DXSaveSurfaceToFile's checks. Prints "<check> <value>" (hex) for each. Built and run
 * by tests/golden/probe_d3dx.py; its output is tests/golden/d3dx_probe.hr, read by tests/test_arguments.py
 * and tests/test_shapes.py. A check that crashes the runtime ends the output; the driver reruns from the
 * next one (argv[1]). */
#include <windows.h>
#include <d3d9.h>
#include <d3dx9.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static IDirect3D9 *d3d;
static IDirect3DDevice9 *dev;
static int first, index;

static void report(const char *name, unsigned long value) {
  printf("%s %08lx\n", name, value);
  fflush(stdout);
}

#define CHECK(name, expr) do { if (index++ >= first) report(name, (unsigned long)(expr)); } while (0)

static HRESULT keep(HRESULT hr, ID3DXMesh *mesh) {
  if (SUCCEEDED(hr) && mesh) mesh->lpVtbl->Release(mesh);
  return hr;
}

static HRESULT sphere(float r, UINT slices, UINT stacks) {
  ID3DXMesh *m = NULL;
  return keep(D3DXCreateSphere(dev, r, slices, stacks, &m, NULL), m);
}

static HRESULT cylinder(float r1, float r2, float len, UINT slices, UINT stacks) {
  ID3DXMesh *m = NULL;
  return keep(D3DXCreateCylinder(dev, r1, r2, len, slices, stacks, &m, NULL), m);
}

static HRESULT torus(float inner, float outer, UINT sides, UINT rings) {
  ID3DXMesh *m = NULL;
  return keep(D3DXCreateTorus(dev, inner, outer, sides, rings, &m, NULL), m);
}

static HRESULT box(float w, float h, float d) {
  ID3DXMesh *m = NULL;
  return keep(D3DXCreateBox(dev, w, h, d, &m, NULL), m);
}

/* Device state a DrawSubset may change, set to something no mesh uses. */
static void reset_state(void) {
  IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZRHW);
  IDirect3DDevice9_SetStreamSource(dev, 0, NULL, 0, 0);
  IDirect3DDevice9_SetIndices(dev, NULL);
}

static DWORD fvf_now(void) {
  DWORD fvf = 0xdeadbeef;
  IDirect3DDevice9_GetFVF(dev, &fvf);
  return fvf;
}

/* 1 when stream 0 is the mesh's vertex buffer, 0 when it is not; the offset and stride in *offset, *stride. */
static int stream_is(ID3DXMesh *mesh, UINT *offset, UINT *stride) {
  IDirect3DVertexBuffer9 *bound = NULL, *own = NULL;
  int same;
  *offset = *stride = 0xdeadbeef;
  IDirect3DDevice9_GetStreamSource(dev, 0, &bound, offset, stride);
  mesh->lpVtbl->GetVertexBuffer(mesh, &own);
  same = bound != NULL && bound == own;
  if (bound) IDirect3DVertexBuffer9_Release(bound);
  if (own) IDirect3DVertexBuffer9_Release(own);
  return same;
}

static int indices_are(ID3DXMesh *mesh) {
  IDirect3DIndexBuffer9 *bound = NULL, *own = NULL;
  int same;
  IDirect3DDevice9_GetIndices(dev, &bound);
  mesh->lpVtbl->GetIndexBuffer(mesh, &own);
  same = bound != NULL && bound == own;
  if (bound) IDirect3DIndexBuffer9_Release(bound);
  if (own) IDirect3DIndexBuffer9_Release(own);
  return same;
}

static int declaration_set(void) {
  IDirect3DVertexDeclaration9 *decl = NULL;
  IDirect3DDevice9_GetVertexDeclaration(dev, &decl);
  if (decl) IDirect3DVertexDeclaration9_Release(decl);
  return decl != NULL;
}

/* The state after a DrawSubset, one check each: prefix_fvf, prefix_stream_is_mesh, ... */
#define AFTER(prefix, mesh) do { \
    UINT offset_, stride_; int same_ = stream_is(mesh, &offset_, &stride_); \
    CHECK(prefix "_fvf", fvf_now()); \
    CHECK(prefix "_declaration_set", declaration_set()); \
    CHECK(prefix "_stream_is_mesh", same_); \
    CHECK(prefix "_stream_offset", offset_); \
    CHECK(prefix "_stream_stride", stride_); \
    CHECK(prefix "_indices_are_mesh", indices_are(mesh)); \
  } while (0)

static HRESULT save(const char *file, D3DXIMAGE_FILEFORMAT format, IDirect3DSurface9 *surface, const RECT *rect) {
  return D3DXSaveSurfaceToFileA(file, format, surface, NULL, rect);
}

int main(int argc, char **argv) {
  WNDCLASSA wc;
  HWND window;
  ID3DXMesh *mesh = NULL;
  IDirect3DSurface9 *back = NULL;
  char path[MAX_PATH];
  RECT inside = {0, 0, 8, 8}, beyond = {0, 0, 128, 8}, inverted = {8, 0, 0, 8}, empty = {8, 0, 8, 8};
  RECT negative = {-4, 0, 8, 8};
  float nan_value = (float)NAN;
  first = argc > 1 ? atoi(argv[1]) : 0;
  memset(&wc, 0, sizeof(wc));
  wc.lpfnWndProc = DefWindowProcA;
  wc.lpszClassName = "probe";
  RegisterClassA(&wc);
  window = CreateWindowA("probe", "probe", WS_OVERLAPPEDWINDOW, 0, 0, 64, 64, 0, 0, 0, 0);
  d3d = Direct3DCreate9(D3D_SDK_VERSION);
  {
    D3DPRESENT_PARAMETERS pp;
    HRESULT hr;
    memset(&pp, 0, sizeof(pp));
    pp.Windowed = TRUE;
    pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
    pp.BackBufferWidth = 64;
    pp.BackBufferHeight = 64;
    pp.BackBufferFormat = D3DFMT_X8R8G8B8;
    pp.EnableAutoDepthStencil = TRUE;
    pp.AutoDepthStencilFormat = D3DFMT_D24S8;
    pp.hDeviceWindow = window;
    hr = IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev);
    report("setup", hr);
    if (FAILED(hr)) return 1;
  }

  /* --- shape arguments --- */
  CHECK("sphere_ok", sphere(1, 8, 8));
  CHECK("sphere_slices_0", sphere(1, 0, 8));
  CHECK("sphere_slices_1", sphere(1, 1, 8));
  CHECK("sphere_slices_2", sphere(1, 2, 8));
  CHECK("sphere_slices_3", sphere(1, 3, 8));
  CHECK("sphere_stacks_0", sphere(1, 8, 0));
  CHECK("sphere_stacks_1", sphere(1, 8, 1));
  CHECK("sphere_stacks_2", sphere(1, 8, 2));
  CHECK("sphere_radius_negative", sphere(-1, 8, 8));
  CHECK("sphere_radius_minus_zero", sphere(-0.0f, 8, 8));
  CHECK("sphere_radius_zero", sphere(0, 8, 8));
  CHECK("sphere_radius_nan", sphere(nan_value, 8, 8));
  CHECK("sphere_radius_inf", sphere((float)INFINITY, 8, 8));
  CHECK("cylinder_ok", cylinder(1, 0.5f, 2, 8, 3));
  CHECK("cylinder_slices_1", cylinder(1, 1, 1, 1, 3));
  CHECK("cylinder_slices_2", cylinder(1, 1, 1, 2, 3));
  CHECK("cylinder_stacks_0", cylinder(1, 1, 1, 8, 0));
  CHECK("cylinder_stacks_1", cylinder(1, 1, 1, 8, 1));
  CHECK("cylinder_radius1_negative", cylinder(-1, 1, 1, 8, 3));
  CHECK("cylinder_radius2_negative", cylinder(1, -1, 1, 8, 3));
  CHECK("cylinder_length_negative", cylinder(1, 1, -1, 8, 3));
  CHECK("cylinder_length_zero", cylinder(1, 1, 0, 8, 3));
  CHECK("torus_ok", torus(0.25f, 1, 8, 8));
  CHECK("torus_sides_2", torus(0.25f, 1, 2, 8));
  CHECK("torus_sides_3", torus(0.25f, 1, 3, 8));
  CHECK("torus_rings_2", torus(0.25f, 1, 8, 2));
  CHECK("torus_rings_3", torus(0.25f, 1, 8, 3));
  CHECK("torus_inner_negative", torus(-0.25f, 1, 8, 8));
  CHECK("torus_outer_negative", torus(0.25f, -1, 8, 8));
  CHECK("box_ok", box(1, 2, 3));
  CHECK("box_zero", box(0, 0, 0));
  CHECK("box_width_negative", box(-1, 1, 1));
  CHECK("box_height_negative", box(1, -1, 1));
  CHECK("box_depth_negative", box(1, 1, -1));
  CHECK("box_width_nan", box(nan_value, 1, 1));
  CHECK("sphere_null_device", D3DXCreateSphere(NULL, 1, 8, 8, &mesh, NULL));
  CHECK("box_null_device", D3DXCreateBox(NULL, 1, 1, 1, &mesh, NULL));
  CHECK("sphere_null_mesh", D3DXCreateSphere(dev, 1, 8, 8, NULL, NULL));

  /* --- DrawSubset: what it leaves set on the device --- */
  mesh = NULL;
  D3DXCreateSphere(dev, 1, 8, 8, &mesh, NULL);
  CHECK("mesh_fvf", mesh->lpVtbl->GetFVF(mesh));
  CHECK("mesh_bytes_per_vertex", mesh->lpVtbl->GetNumBytesPerVertex(mesh));
  reset_state();
  CHECK("drawsubset_outside_scene", mesh->lpVtbl->DrawSubset(mesh, 0));
  AFTER("drawsubset_outside", mesh);
  reset_state();
  CHECK("drawsubset_absent_outside_scene", mesh->lpVtbl->DrawSubset(mesh, 1));
  AFTER("drawsubset_absent", mesh);
  reset_state();
  IDirect3DDevice9_BeginScene(dev);
  CHECK("drawsubset_inside_scene", mesh->lpVtbl->DrawSubset(mesh, 0));
  IDirect3DDevice9_EndScene(dev);
  AFTER("drawsubset_inside", mesh);
  CHECK("drawsubset_huge_id", mesh->lpVtbl->DrawSubset(mesh, 0xFFFFFFFFu));

  /* --- D3DXSaveSurfaceToFile --- */
  IDirect3DDevice9_GetBackBuffer(dev, 0, 0, D3DBACKBUFFER_TYPE_MONO, &back);
  GetTempPathA(sizeof(path) - 16, path);
  strcat(path, "d3dx_probe.bmp");
  CHECK("save_bmp", save(path, D3DXIFF_BMP, back, NULL));
  CHECK("save_png", save(path, D3DXIFF_PNG, back, NULL));
  CHECK("save_format_99", save(path, (D3DXIMAGE_FILEFORMAT)99, back, NULL));
  CHECK("save_null_surface", save(path, D3DXIFF_BMP, NULL, NULL));
  CHECK("save_rect_inside", save(path, D3DXIFF_BMP, back, &inside));
  CHECK("save_rect_beyond", save(path, D3DXIFF_BMP, back, &beyond));
  CHECK("save_rect_inverted", save(path, D3DXIFF_BMP, back, &inverted));
  CHECK("save_rect_empty", save(path, D3DXIFF_BMP, back, &empty));
  CHECK("save_rect_negative", save(path, D3DXIFF_BMP, back, &negative));
  CHECK("save_format_jpg", save(path, D3DXIFF_JPG, back, NULL));
  CHECK("save_format_tga", save(path, D3DXIFF_TGA, back, NULL));
  CHECK("save_format_dds", save(path, D3DXIFF_DDS, back, NULL));
  CHECK("save_format_ppm", save(path, D3DXIFF_PPM, back, NULL));
  CHECK("save_format_dib", save(path, D3DXIFF_DIB, back, NULL));
  CHECK("save_format_hdr", save(path, D3DXIFF_HDR, back, NULL));
  CHECK("save_format_pfm", save(path, D3DXIFF_PFM, back, NULL));
  CHECK("save_null_file", save(NULL, D3DXIFF_BMP, back, NULL));
  DeleteFileA(path);

  IDirect3DSurface9_Release(back);
  mesh->lpVtbl->Release(mesh);
  IDirect3DDevice9_Release(dev);
  IDirect3D9_Release(d3d);
  return 0;
}
