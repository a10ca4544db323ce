/* The SDK's Tutorial 6 "Meshes" on a real Direct3D 9 with D3DX, for goldens of samples/tut06_meshes.py:
 * InitD3D, InitGeometry (D3DXLoadMeshFromX of Tiger.x with D3DXMESH_SYSTEMMEM, the materials with Ambient =
 * Diffuse, D3DXCreateTextureFromFileA per material, the "..\" fallback), SetupMatrices and Render as the
 * SDK has them, with timeGetTime() replaced by the time asked. Run in the folder holding the sample's
 * Tiger.x and tiger.bmp; for each SIZE:TIME_MS argument it writes FOLDER\tut06_SIZE__tTIME.ppm.
 * Built and run by tests/oracle/capture_tut06.py. */
#include <windows.h>
#include <d3d9.h>
#include <d3dx9.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static IDirect3D9 *g_pD3D;
static IDirect3DDevice9 *g_pd3dDevice;
static ID3DXMesh *g_pMesh;
static D3DMATERIAL9 *g_pMeshMaterials;
static IDirect3DTexture9 **g_pMeshTextures;
static DWORD g_dwNumMaterials;
static HWND window;

static HRESULT InitD3D(int size) {
  D3DPRESENT_PARAMETERS d3dpp;
  ZeroMemory(&d3dpp, sizeof(d3dpp));
  d3dpp.Windowed = TRUE;
  d3dpp.SwapEffect = D3DSWAPEFFECT_DISCARD;
  d3dpp.BackBufferFormat = D3DFMT_UNKNOWN;
  d3dpp.BackBufferWidth = size;
  d3dpp.BackBufferHeight = size;
  d3dpp.EnableAutoDepthStencil = TRUE;
  d3dpp.AutoDepthStencilFormat = D3DFMT_D16;
  if (FAILED(IDirect3D9_CreateDevice(g_pD3D, D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, window,
                                     D3DCREATE_SOFTWARE_VERTEXPROCESSING, &d3dpp, &g_pd3dDevice)))
    return E_FAIL;
  IDirect3DDevice9_SetRenderState(g_pd3dDevice, D3DRS_ZENABLE, TRUE);
  IDirect3DDevice9_SetRenderState(g_pd3dDevice, D3DRS_AMBIENT, 0xffffffff);
  return S_OK;
}

static HRESULT InitGeometry(void) {
  ID3DXBuffer *pD3DXMtrlBuffer;
  D3DXMATERIAL *d3dxMaterials;
  DWORD i;
  if (FAILED(D3DXLoadMeshFromXA("Tiger.x", D3DXMESH_SYSTEMMEM, g_pd3dDevice, NULL, &pD3DXMtrlBuffer, NULL,
                                &g_dwNumMaterials, &g_pMesh))) {
    if (FAILED(D3DXLoadMeshFromXA("..\\Tiger.x", D3DXMESH_SYSTEMMEM, g_pd3dDevice, NULL, &pD3DXMtrlBuffer,
                                  NULL, &g_dwNumMaterials, &g_pMesh))) {
      printf("Could not find tiger.x\n");
      return E_FAIL;
    }
  }
  d3dxMaterials = (D3DXMATERIAL *)pD3DXMtrlBuffer->lpVtbl->GetBufferPointer(pD3DXMtrlBuffer);
  g_pMeshMaterials = calloc(g_dwNumMaterials, sizeof(D3DMATERIAL9));
  g_pMeshTextures = calloc(g_dwNumMaterials, sizeof(IDirect3DTexture9 *));
  for (i = 0; i < g_dwNumMaterials; i++) {
    g_pMeshMaterials[i] = d3dxMaterials[i].MatD3D;
    g_pMeshMaterials[i].Ambient = g_pMeshMaterials[i].Diffuse;
    g_pMeshTextures[i] = NULL;
    if (d3dxMaterials[i].pTextureFilename != NULL && lstrlenA(d3dxMaterials[i].pTextureFilename) > 0) {
      if (FAILED(D3DXCreateTextureFromFileA(g_pd3dDevice, d3dxMaterials[i].pTextureFilename, &g_pMeshTextures[i]))) {
        CHAR strTexture[MAX_PATH];
        strcpy(strTexture, "..\\");
        strcat(strTexture, d3dxMaterials[i].pTextureFilename);
        if (FAILED(D3DXCreateTextureFromFileA(g_pd3dDevice, strTexture, &g_pMeshTextures[i])))
          printf("Could not find texture map\n");
      }
    }
  }
  pD3DXMtrlBuffer->lpVtbl->Release(pD3DXMtrlBuffer);
  return S_OK;
}

static void Cleanup(void) {
  DWORD i;
  for (i = 0; i < g_dwNumMaterials; i++)
    if (g_pMeshTextures[i]) IDirect3DTexture9_Release(g_pMeshTextures[i]);
  free(g_pMeshTextures);
  free(g_pMeshMaterials);
  g_pMesh->lpVtbl->Release(g_pMesh);
  IDirect3DDevice9_Release(g_pd3dDevice);
}

static void SetupMatrices(DWORD time) {
  D3DXMATRIX matWorld, matView, matProj; /* D3DXMATRIXA16 in the SDK (C++ only) */
  D3DXVECTOR3 vEyePt = {0.0f, 3.0f, -5.0f}, vLookatPt = {0.0f, 0.0f, 0.0f}, vUpVec = {0.0f, 1.0f, 0.0f};
  D3DXMatrixRotationY(&matWorld, time / 1000.0f);
  IDirect3DDevice9_SetTransform(g_pd3dDevice, D3DTS_WORLD, &matWorld);
  D3DXMatrixLookAtLH(&matView, &vEyePt, &vLookatPt, &vUpVec);
  IDirect3DDevice9_SetTransform(g_pd3dDevice, D3DTS_VIEW, &matView);
  D3DXMatrixPerspectiveFovLH(&matProj, D3DX_PI / 4, 1.0f, 1.0f, 100.0f);
  IDirect3DDevice9_SetTransform(g_pd3dDevice, D3DTS_PROJECTION, &matProj);
}

static void Render(DWORD time) {
  DWORD i;
  IDirect3DDevice9_Clear(g_pd3dDevice, 0, NULL, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, D3DCOLOR_XRGB(0, 0, 255), 1.0f, 0);
  if (SUCCEEDED(IDirect3DDevice9_BeginScene(g_pd3dDevice))) {
    SetupMatrices(time);
    for (i = 0; i < g_dwNumMaterials; i++) {
      IDirect3DDevice9_SetMaterial(g_pd3dDevice, &g_pMeshMaterials[i]);
      IDirect3DDevice9_SetTexture(g_pd3dDevice, 0, (IDirect3DBaseTexture9 *)g_pMeshTextures[i]);
      g_pMesh->lpVtbl->DrawSubset(g_pMesh, i);
    }
    IDirect3DDevice9_EndScene(g_pd3dDevice);
  }
}

static void dump(const char *path, int size) {
  IDirect3DSurface9 *rt, *sys;
  D3DLOCKED_RECT lr;
  int x, y;
  FILE *f;
  IDirect3DDevice9_GetRenderTarget(g_pd3dDevice, 0, &rt);
  IDirect3DDevice9_CreateOffscreenPlainSurface(g_pd3dDevice, size, size, D3DFMT_X8R8G8B8, D3DPOOL_SYSTEMMEM, &sys, NULL);
  IDirect3DDevice9_GetRenderTargetData(g_pd3dDevice, rt, sys);
  IDirect3DSurface9_LockRect(sys, &lr, NULL, D3DLOCK_READONLY);
  f = fopen(path, "wb");
  fprintf(f, "P6\n%d %d\n255\n", size, size);
  for (y = 0; y < size; y++)
    for (x = 0; x < size; x++) {
      DWORD c = ((DWORD *)((BYTE *)lr.pBits + lr.Pitch * y))[x];
      unsigned char px[3] = {(c >> 16) & 255, (c >> 8) & 255, c & 255};
      fwrite(px, 1, 3, f);
    }
  fclose(f);
  IDirect3DSurface9_UnlockRect(sys);
  IDirect3DSurface9_Release(sys);
  IDirect3DSurface9_Release(rt);
}

int main(int argc, char **argv) {
  WNDCLASSA wc;
  int i;
  memset(&wc, 0, sizeof(wc));
  wc.lpfnWndProc = DefWindowProcA;
  wc.lpszClassName = "D3D Tutorial";
  RegisterClassA(&wc);
  window = CreateWindowA("D3D Tutorial", "D3D Tutorial 06: Meshes", WS_OVERLAPPEDWINDOW, 100, 100, 300, 300, 0, 0, 0, 0);
  g_pD3D = Direct3DCreate9(D3D_SDK_VERSION);
  for (i = 2; i < argc; i++) {
    int size = 0, time = 0;
    char path[MAX_PATH];
    sscanf(argv[i], "%d:%d", &size, &time);
    if (FAILED(InitD3D(size)) || FAILED(InitGeometry())) return 1;
    Render((DWORD)time);
    snprintf(path, sizeof(path), "%s\\tut06_%d__t%04d.ppm", argv[1], size, time);
    dump(path, size);
    printf("dump %s\n", path);
    fflush(stdout);
    Cleanup();
  }
  IDirect3D9_Release(g_pD3D);
  DestroyWindow(window);
  return 0;
}
