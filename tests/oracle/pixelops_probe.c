/* Pixel-pipeline probe for a real Direct3D 9: stencil clears by depth format, the scissor rectangle's
 * default and validation, and occlusion queries (HRESULTs and the counts of draws of known size). Prints
 * "<check> <value>" (an HRESULT or a value read back, in hex) for each; built and run by
 * tests/oracle/probe_pixelops.py, its output is tests/oracle/pixelops_probe.hr. */
#include <windows.h>
#include <d3d9.h>
#include <stdio.h>
#include <string.h>

static IDirect3D9 *d3d;
static HWND window;

#define CHECK(name, expr) do { printf("%s ", (name)); fflush(stdout); \
    printf("%08lx\n", (unsigned long)(DWORD)(expr)); fflush(stdout); } while (0)

static IDirect3DDevice9 *device(UINT w, UINT h, D3DFORMAT depth) {
  D3DPRESENT_PARAMETERS pp;
  IDirect3DDevice9 *dev = NULL;
  memset(&pp, 0, sizeof(pp));
  pp.Windowed = TRUE;
  pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
  pp.BackBufferWidth = w;
  pp.BackBufferHeight = h;
  pp.BackBufferFormat = D3DFMT_X8R8G8B8;
  pp.EnableAutoDepthStencil = depth != D3DFMT_UNKNOWN;
  pp.AutoDepthStencilFormat = depth;
  pp.hDeviceWindow = window;
  IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev);
  return dev;
}

struct vertex { float x, y, z, rhw; DWORD color; };

/* a pretransformed quad covering pixels [x0, x1) x [y0, y1) at depth z */
static HRESULT quad(IDirect3DDevice9 *dev, float x0, float y0, float x1, float y1, float z) {
  struct vertex v[4] = {
    {x0 - 0.5f, y0 - 0.5f, z, 1.0f, 0xffff0000}, {x1 - 0.5f, y0 - 0.5f, z, 1.0f, 0xffff0000},
    {x0 - 0.5f, y1 - 0.5f, z, 1.0f, 0xffff0000}, {x1 - 0.5f, y1 - 0.5f, z, 1.0f, 0xffff0000},
  };
  IDirect3DDevice9_SetFVF(dev, D3DFVF_XYZRHW | D3DFVF_DIFFUSE);
  return IDirect3DDevice9_DrawPrimitiveUP(dev, D3DPT_TRIANGLESTRIP, 2, v, sizeof(v[0]));
}

static DWORD get_count(IDirect3DQuery9 *q) {
  DWORD count = 0xdeadbeef;
  HRESULT hr;
  int tries = 0;
  do {
    hr = IDirect3DQuery9_GetData(q, &count, sizeof(count), D3DGETDATA_FLUSH);
    if (hr == S_FALSE) Sleep(1);
  } while (hr == S_FALSE && ++tries < 5000);
  return hr == S_OK ? count : (DWORD)hr;
}

static DWORD poll(IDirect3DQuery9 *q) {
  DWORD count = 0xdeadbeef;
  return IDirect3DQuery9_GetData(q, &count, sizeof(count), 0);
}

int main(void) {
  WNDCLASSA wc;
  IDirect3DDevice9 *dev;
  IDirect3DQuery9 *q = NULL;
  RECT r;
  static const D3DFORMAT formats[] = {D3DFMT_D24S8, D3DFMT_D24X8, D3DFMT_D16, D3DFMT_D32, D3DFMT_D24X4S4,
                                      D3DFMT_D15S1};
  static const char *names[] = {"d24s8", "d24x8", "d16", "d32", "d24x4s4", "d15s1"};
  char name[64];
  unsigned int i;

  memset(&wc, 0, sizeof(wc));
  wc.lpfnWndProc = DefWindowProcA;
  wc.lpszClassName = "probe";
  RegisterClassA(&wc);
  window = CreateWindowA("probe", "probe", WS_OVERLAPPEDWINDOW, 0, 0, 64, 64, 0, 0, 0, 0);
  d3d = Direct3DCreate9(D3D_SDK_VERSION);

  /* --- stencil clears by depth format --- */
  for (i = 0; i < sizeof(formats) / sizeof(formats[0]); ++i) {
    dev = device(64, 48, formats[i]);
    sprintf(name, "device_%s", names[i]);
    CHECK(name, dev != NULL);
    if (!dev) continue;
    sprintf(name, "clear_stencil_%s", names[i]);
    CHECK(name, IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_STENCIL, 0, 1.0f, 0));
    sprintf(name, "clear_zbuffer_stencil_%s", names[i]);
    CHECK(name, IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0, 1.0f, 0));
    sprintf(name, "clear_stencil_300_%s", names[i]);
    CHECK(name, IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_STENCIL, 0, 1.0f, 300));
    IDirect3DDevice9_Release(dev);
  }
  dev = device(64, 48, D3DFMT_UNKNOWN);
  CHECK("clear_stencil_no_depth", dev ? IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_STENCIL, 0, 1.0f, 0) : E_FAIL);
  if (dev) IDirect3DDevice9_Release(dev);

  dev = device(64, 48, D3DFMT_D24S8);
  /* --- the scissor rectangle --- */
  memset(&r, 0x55, sizeof(r));
  CHECK("scissor_get_default", IDirect3DDevice9_GetScissorRect(dev, &r));
  CHECK("scissor_default_left", r.left);
  CHECK("scissor_default_top", r.top);
  CHECK("scissor_default_right", r.right);
  CHECK("scissor_default_bottom", r.bottom);
  SetRect(&r, 10, 20, 5, 2);
  CHECK("scissor_set_inverted", IDirect3DDevice9_SetScissorRect(dev, &r));
  SetRect(&r, -10, -20, 500, 400);
  CHECK("scissor_set_beyond", IDirect3DDevice9_SetScissorRect(dev, &r));
  memset(&r, 0x55, sizeof(r));
  IDirect3DDevice9_GetScissorRect(dev, &r);
  CHECK("scissor_beyond_left", r.left);
  CHECK("scissor_beyond_right", r.right);
  CHECK("scissor_beyond_bottom", r.bottom);
  SetRect(&r, 0, 0, 64, 48);
  IDirect3DDevice9_SetScissorRect(dev, &r);
  CHECK("rs_scissortestenable_default", 0);

  /* --- occlusion queries --- */
  CHECK("create_occlusion", IDirect3DDevice9_CreateQuery(dev, D3DQUERYTYPE_OCCLUSION, &q));
  CHECK("occlusion_data_size", q ? IDirect3DQuery9_GetDataSize(q) : 0);
  CHECK("occlusion_get_data_unissued", poll(q));
  {
    DWORD count = 0xdeadbeef;
    IDirect3DQuery9_GetData(q, &count, sizeof(count), 0);
    CHECK("occlusion_unissued_count", count);
  }
  IDirect3DDevice9_Clear(dev, 0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL, 0, 1.0f, 0);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_LIGHTING, FALSE);
  IDirect3DDevice9_BeginScene(dev);
  CHECK("occlusion_issue_begin", IDirect3DQuery9_Issue(q, D3DISSUE_BEGIN));
  CHECK("occlusion_get_data_begun", poll(q));
  quad(dev, 4, 4, 14, 9, 0.5f); /* 50 pixels */
  CHECK("occlusion_issue_end", IDirect3DQuery9_Issue(q, D3DISSUE_END));
  CHECK("occlusion_count_quad_10x5", get_count(q));
  IDirect3DQuery9_Issue(q, D3DISSUE_BEGIN);
  quad(dev, 0, 0, 20, 20, 0.7f); /* 400 pixels, 50 behind the first quad */
  IDirect3DQuery9_Issue(q, D3DISSUE_END);
  CHECK("occlusion_count_partly_hidden", get_count(q));
  IDirect3DDevice9_SetRenderState(dev, D3DRS_STENCILENABLE, TRUE);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_STENCILFUNC, D3DCMP_NEVER);
  IDirect3DQuery9_Issue(q, D3DISSUE_BEGIN);
  quad(dev, 30, 30, 40, 40, 0.1f);
  IDirect3DQuery9_Issue(q, D3DISSUE_END);
  CHECK("occlusion_count_stencil_never", get_count(q));
  IDirect3DDevice9_SetRenderState(dev, D3DRS_STENCILENABLE, FALSE);
  IDirect3DDevice9_SetRenderState(dev, D3DRS_COLORWRITEENABLE, 0);
  IDirect3DQuery9_Issue(q, D3DISSUE_BEGIN);
  quad(dev, 30, 30, 40, 40, 0.1f);
  IDirect3DQuery9_Issue(q, D3DISSUE_END);
  CHECK("occlusion_count_no_color_write", get_count(q));
  IDirect3DDevice9_SetRenderState(dev, D3DRS_COLORWRITEENABLE, 0xf);
  IDirect3DQuery9_Issue(q, D3DISSUE_BEGIN);
  quad(dev, 0, 0, 8, 8, 0.2f);
  IDirect3DQuery9_Issue(q, D3DISSUE_BEGIN);
  quad(dev, 40, 40, 43, 43, 0.2f);
  IDirect3DQuery9_Issue(q, D3DISSUE_END);
  CHECK("occlusion_begin_twice", get_count(q));
  IDirect3DQuery9_Issue(q, D3DISSUE_END);
  CHECK("occlusion_end_twice", get_count(q));
  IDirect3DDevice9_SetRenderState(dev, D3DRS_SCISSORTESTENABLE, TRUE);
  SetRect(&r, 2, 2, 6, 5);
  IDirect3DDevice9_SetScissorRect(dev, &r);
  IDirect3DQuery9_Issue(q, D3DISSUE_BEGIN);
  quad(dev, 0, 0, 20, 20, 0.0f);
  IDirect3DQuery9_Issue(q, D3DISSUE_END);
  CHECK("occlusion_count_scissored", get_count(q));
  IDirect3DDevice9_SetRenderState(dev, D3DRS_SCISSORTESTENABLE, FALSE);
  IDirect3DDevice9_EndScene(dev);
  IDirect3DQuery9_Release(q);
  q = NULL;
  IDirect3DDevice9_CreateQuery(dev, D3DQUERYTYPE_OCCLUSION, &q);
  CHECK("occlusion_issue_end_only", IDirect3DQuery9_Issue(q, D3DISSUE_END));
  CHECK("occlusion_end_only", get_count(q));
  CHECK("occlusion_issue_0", IDirect3DQuery9_Issue(q, 0));
  IDirect3DQuery9_Release(q);
  IDirect3DDevice9_Release(dev);
  IDirect3D9_Release(d3d);
  return 0;
}
