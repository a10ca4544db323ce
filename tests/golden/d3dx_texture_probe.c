/* D3DX texture-file probe for a real Direct3D 9 with D3DX: for the image files in tests/data/textures it
 * records what D3DXGetImageInfoFromFile reports, and, for D3DXCreateTextureFromFile(Ex) with a range of
 * arguments, D3DXCreateCubeTextureFromFile, D3DXFilterTexture and D3DXSaveTextureToFile, the HRESULT and
 * every level's description and bytes read back with LockRect. Built and run by
 * tests/golden/probe_d3dx_texture.py (argv[1]: the data folder, argv[2]: a folder for saved files); its
 * output is tests/golden/d3dx_texture_probe.hr, read by tests/test_d3dx_texture.py.
 *
 * Output lines: "case NAME HR", then for a success "info W H DEPTH MIPS FORMAT RTYPE IFF" (where an info
 * was asked for) and "level FACE LEVEL W H FORMAT POOL" followed by one "row HEX" per texel row (per block
 * row for DXT). */
#include <windows.h>
#include <d3d9.h>
#include <d3dx9.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static IDirect3D9 *d3d;
static IDirect3DDevice9 *dev;
static char data_dir[MAX_PATH], save_dir[MAX_PATH];

static const char *path(const char *dir, const char *name) {
  static char buffer[2][MAX_PATH];
  static int which;
  which ^= 1;
  snprintf(buffer[which], MAX_PATH, "%s\\%s", dir, name);
  return buffer[which];
}

static void row_size(D3DFORMAT format, UINT w, UINT h, UINT *rows, UINT *bytes) {
  switch (format) {
    case D3DFMT_DXT1: *rows = (h + 3) / 4; *bytes = (w + 3) / 4 * 8; return;
    case D3DFMT_DXT2: case D3DFMT_DXT3: case D3DFMT_DXT4: case D3DFMT_DXT5:
      *rows = (h + 3) / 4; *bytes = (w + 3) / 4 * 16; return;
    case D3DFMT_A8R8G8B8: case D3DFMT_X8R8G8B8: case D3DFMT_A8B8G8R8: case D3DFMT_X8B8G8R8:
      *rows = h; *bytes = w * 4; return;
    case D3DFMT_R8G8B8: *rows = h; *bytes = w * 3; return;
    case D3DFMT_L8: case D3DFMT_A8: case D3DFMT_P8: *rows = h; *bytes = w; return;
    default: *rows = h; *bytes = w * 2; return;
  }
}

static void dump_rect(D3DLOCKED_RECT *lr, D3DFORMAT format, UINT w, UINT h) {
  UINT rows, bytes, y, x;
  row_size(format, w, h, &rows, &bytes);
  for (y = 0; y < rows; y++) {
    const unsigned char *p = (const unsigned char *)lr->pBits + y * lr->Pitch;
    printf("row ");
    for (x = 0; x < bytes; x++) printf("%02x", p[x]);
    printf("\n");
  }
}

static void dump_texture(IDirect3DBaseTexture9 *base) {
  DWORD levels = IDirect3DBaseTexture9_GetLevelCount(base), l, f;
  if (IDirect3DBaseTexture9_GetType(base) == D3DRTYPE_CUBETEXTURE) {
    IDirect3DCubeTexture9 *cube = (IDirect3DCubeTexture9 *)base;
    for (f = 0; f < 6; f++)
      for (l = 0; l < levels; l++) {
        D3DSURFACE_DESC d;
        D3DLOCKED_RECT lr;
        IDirect3DCubeTexture9_GetLevelDesc(cube, l, &d);
        printf("level %lu %lu %u %u %08x %u\n", f, l, d.Width, d.Height, d.Format, d.Pool);
        if (SUCCEEDED(IDirect3DCubeTexture9_LockRect(cube, f, l, &lr, NULL, D3DLOCK_READONLY))) {
          dump_rect(&lr, d.Format, d.Width, d.Height);
          IDirect3DCubeTexture9_UnlockRect(cube, f, l);
        }
      }
  } else {
    IDirect3DTexture9 *tex = (IDirect3DTexture9 *)base;
    for (l = 0; l < levels; l++) {
      D3DSURFACE_DESC d;
      D3DLOCKED_RECT lr;
      IDirect3DTexture9_GetLevelDesc(tex, l, &d);
      printf("level 0 %lu %u %u %08x %u\n", l, d.Width, d.Height, d.Format, d.Pool);
      if (SUCCEEDED(IDirect3DTexture9_LockRect(tex, l, &lr, NULL, D3DLOCK_READONLY))) {
        dump_rect(&lr, d.Format, d.Width, d.Height);
        IDirect3DTexture9_UnlockRect(tex, l);
      }
    }
  }
  fflush(stdout);
}

static void info_line(const D3DXIMAGE_INFO *i) {
  printf("info %u %u %u %u %08x %u %u\n", i->Width, i->Height, i->Depth, i->MipLevels, i->Format,
         i->ResourceType, i->ImageFileFormat);
}

static void finish(const char *name, HRESULT hr, IDirect3DBaseTexture9 *t, const D3DXIMAGE_INFO *info) {
  printf("case %s %08lx\n", name, (unsigned long)hr);
  if (SUCCEEDED(hr) && info) info_line(info);
  if (SUCCEEDED(hr) && t) {
    dump_texture(t);
    IDirect3DBaseTexture9_Release(t);
  }
  fflush(stdout);
}

static void getinfo(const char *file) {
  D3DXIMAGE_INFO info;
  char name[128];
  HRESULT hr;
  memset(&info, 0xcc, sizeof(info));
  hr = D3DXGetImageInfoFromFileA(path(data_dir, file), &info);
  snprintf(name, sizeof(name), "getinfo:%s", file);
  finish(name, hr, NULL, &info);
}

static void load(const char *file) {
  IDirect3DTexture9 *t = NULL;
  char name[128];
  HRESULT hr = D3DXCreateTextureFromFileA(dev, path(data_dir, file), &t);
  snprintf(name, sizeof(name), "load:%s", file);
  finish(name, hr, (IDirect3DBaseTexture9 *)t, NULL);
}

static void loadcube(const char *file) {
  IDirect3DCubeTexture9 *t = NULL;
  char name[128];
  HRESULT hr = D3DXCreateCubeTextureFromFileA(dev, path(data_dir, file), &t);
  snprintf(name, sizeof(name), "loadcube:%s", file);
  finish(name, hr, (IDirect3DBaseTexture9 *)t, NULL);
}

/* ex NAME FILE W H MIPS USAGE FORMAT POOL FILTER MIPFILTER COLORKEY */
static void ex(const char *name, const char *file, UINT w, UINT h, UINT mips, DWORD usage, D3DFORMAT format,
               D3DPOOL pool, DWORD filter, DWORD mipfilter, D3DCOLOR key) {
  IDirect3DTexture9 *t = NULL;
  D3DXIMAGE_INFO info;
  char full[160];
  HRESULT hr;
  memset(&info, 0xcc, sizeof(info));
  hr = D3DXCreateTextureFromFileExA(dev, path(data_dir, file), w, h, mips, usage, format, pool, filter, mipfilter,
                                    key, &info, NULL, &t);
  snprintf(full, sizeof(full), "ex:%s", name);
  finish(full, hr, (IDirect3DBaseTexture9 *)t, &info);
}

static void excube(const char *name, const char *file, UINT size, UINT mips, D3DFORMAT format, DWORD filter,
                   DWORD mipfilter) {
  IDirect3DCubeTexture9 *t = NULL;
  D3DXIMAGE_INFO info;
  char full[160];
  HRESULT hr;
  memset(&info, 0xcc, sizeof(info));
  hr = D3DXCreateCubeTextureFromFileExA(dev, path(data_dir, file), size, mips, 0, format, D3DPOOL_MANAGED, filter,
                                        mipfilter, 0, &info, NULL, &t);
  snprintf(full, sizeof(full), "excube:%s", name);
  finish(full, hr, (IDirect3DBaseTexture9 *)t, &info);
}

static void *read_all(const char *file, DWORD *size) {
  FILE *f = fopen(path(data_dir, file), "rb");
  void *data;
  long n;
  if (!f) { *size = 0; return NULL; }
  fseek(f, 0, SEEK_END);
  n = ftell(f);
  fseek(f, 0, SEEK_SET);
  data = malloc(n ? n : 1);
  fread(data, 1, n, f);
  fclose(f);
  *size = (DWORD)n;
  return data;
}

static unsigned lcg_state;
static unsigned char lcg(void) {
  lcg_state = lcg_state * 1103515245u + 12345u;
  return (unsigned char)(lcg_state >> 16);
}

/* An 8x8 A8R8G8B8 managed texture with a full chain; level 0 filled from the LCG seeded with `seed`, the
 * other levels zero. */
static IDirect3DTexture9 *pattern_texture(unsigned seed, UINT size) {
  IDirect3DTexture9 *t = NULL;
  D3DLOCKED_RECT lr;
  DWORD levels, l;
  UINT x, y;
  if (FAILED(IDirect3DDevice9_CreateTexture(dev, size, size, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t, NULL)))
    return NULL;
  levels = IDirect3DTexture9_GetLevelCount(t);
  lcg_state = seed;
  for (l = 0; l < levels; l++) {
    UINT w = size >> l ? size >> l : 1;
    IDirect3DTexture9_LockRect(t, l, &lr, NULL, 0);
    for (y = 0; y < w; y++)
      for (x = 0; x < w * 4; x++) ((unsigned char *)lr.pBits)[y * lr.Pitch + x] = l ? 0 : lcg();
    IDirect3DTexture9_UnlockRect(t, l);
  }
  return t;
}

static void filter(const char *name, UINT size, UINT src_level, DWORD mipfilter) {
  IDirect3DTexture9 *t = pattern_texture(7, size);
  char full[160];
  HRESULT hr = D3DXFilterTexture((IDirect3DBaseTexture9 *)t, NULL, src_level, mipfilter);
  snprintf(full, sizeof(full), "filter:%s", name);
  finish(full, hr, (IDirect3DBaseTexture9 *)t, NULL);
}

static void save(const char *name, D3DXIMAGE_FILEFORMAT format, const char *source) {
  IDirect3DTexture9 *t = NULL;
  D3DXIMAGE_INFO info;
  char full[160];
  HRESULT hr = D3DXCreateTextureFromFileA(dev, path(data_dir, source), &t);
  if (SUCCEEDED(hr)) hr = D3DXSaveTextureToFileA(path(save_dir, name), format, (IDirect3DBaseTexture9 *)t, NULL);
  if (t) IDirect3DTexture9_Release(t);
  snprintf(full, sizeof(full), "save:%s", name);
  printf("case %s %08lx\n", full, (unsigned long)hr);
  if (SUCCEEDED(hr) && SUCCEEDED(D3DXGetImageInfoFromFileA(path(save_dir, name), &info))) info_line(&info);
  fflush(stdout);
}

static const char *FILES[] = {
  "rgb24_8x8.bmp", "rgb24_5x3.bmp", "rgb24_12x6.bmp", "rgba32_8x8.bmp", "rgb_8x8.png", "rgba_8x8.png",
  "grey_8x8.png", "greya_8x8.png", "pal_8x8.png", "rgb_8x8.jpg", "rgb24_8x8.tga", "rgba32_8x8.tga",
  "a8r8g8b8_8x8_mips.dds", "a8r8g8b8_8x8.dds", "x8r8g8b8_8x8.dds", "r8g8b8_8x8.dds", "r5g6b5_8x8_mips.dds",
  "a1r5g5b5_8x8.dds", "a4r4g4b4_8x8.dds", "l8_8x8.dds", "a8_8x8.dds", "a8l8_8x8.dds", "dxt1_8x8_mips.dds",
  "dxt3_8x8_mips.dds", "dxt5_8x8_mips.dds", "dxt1_8x8.dds", "cube_a8r8g8b8_4_mips.dds", "not_an_image.txt",
  "missing.bmp", NULL
};

#define DEF D3DX_DEFAULT
#define NP2 D3DX_DEFAULT_NONPOW2
#define FF D3DX_FROM_FILE
#define MAN D3DPOOL_MANAGED
#define ARGB D3DFMT_A8R8G8B8

int main(int argc, char **argv) {
  WNDCLASSA wc;
  HWND window;
  int i;
  if (argc < 3) return 2;
  strcpy(data_dir, argv[1]);
  strcpy(save_dir, argv[2]);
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
    pp.hDeviceWindow = window;
    hr = IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev);
    printf("setup %08lx\n", (unsigned long)hr);
    if (FAILED(hr)) return 1;
  }
  for (i = 0; FILES[i]; i++) getinfo(FILES[i]);
  for (i = 0; FILES[i]; i++) load(FILES[i]);
  loadcube("cube_a8r8g8b8_4_mips.dds");
  loadcube("rgb24_8x8.bmp");
  loadcube("a8r8g8b8_8x8.dds");
  loadcube("missing.bmp");

  /* sizes and filters of a non-power-of-two image */
  ex("5x3_default", "rgb24_5x3.bmp", DEF, DEF, DEF, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("5x3_nonpow2", "rgb24_5x3.bmp", NP2, NP2, DEF, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("5x3_fromfile", "rgb24_5x3.bmp", FF, FF, DEF, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("5x3_zero", "rgb24_5x3.bmp", 0, 0, DEF, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("5x3_filter_none", "rgb24_5x3.bmp", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, MAN, D3DX_FILTER_NONE, DEF, 0);
  ex("5x3_filter_point", "rgb24_5x3.bmp", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, MAN, D3DX_FILTER_POINT, DEF, 0);
  ex("5x3_filter_linear", "rgb24_5x3.bmp", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, MAN, D3DX_FILTER_LINEAR, DEF, 0);
  ex("5x3_filter_triangle", "rgb24_5x3.bmp", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, MAN, D3DX_FILTER_TRIANGLE, DEF, 0);
  ex("5x3_filter_box", "rgb24_5x3.bmp", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, MAN, D3DX_FILTER_BOX, DEF, 0);
  ex("12x6_default", "rgb24_12x6.bmp", DEF, DEF, DEF, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("12x6_nonpow2_mips", "rgb24_12x6.bmp", NP2, NP2, DEF, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("8x8_to_4x4_box", "rgb24_8x8.bmp", 4, 4, 1, 0, D3DFMT_UNKNOWN, MAN, D3DX_FILTER_BOX, DEF, 0);
  ex("8x8_to_4x4_point", "rgb24_8x8.bmp", 4, 4, 1, 0, D3DFMT_UNKNOWN, MAN, D3DX_FILTER_POINT, DEF, 0);
  ex("8x8_to_4x4_default", "rgb24_8x8.bmp", 4, 4, 1, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("8x8_to_16x16_default", "rgb24_8x8.bmp", 16, 16, 1, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("8x8_to_6x6_point", "rgb24_8x8.bmp", 6, 6, 1, 0, D3DFMT_UNKNOWN, MAN, D3DX_FILTER_POINT, DEF, 0);
  ex("8x8_to_6x6_none", "rgb24_8x8.bmp", 6, 6, 1, 0, D3DFMT_UNKNOWN, MAN, D3DX_FILTER_NONE, DEF, 0);
  ex("8x8_to_12x12_none", "rgb24_8x8.bmp", 12, 12, 1, 0, D3DFMT_UNKNOWN, MAN, D3DX_FILTER_NONE, DEF, 0);
  /* mip filters and counts */
  ex("mip_point", "rgba_8x8.png", DEF, DEF, DEF, 0, D3DFMT_UNKNOWN, MAN, DEF, D3DX_FILTER_POINT, 0);
  ex("mip_box", "rgba_8x8.png", DEF, DEF, DEF, 0, D3DFMT_UNKNOWN, MAN, DEF, D3DX_FILTER_BOX, 0);
  ex("mip_linear", "rgba_8x8.png", DEF, DEF, DEF, 0, D3DFMT_UNKNOWN, MAN, DEF, D3DX_FILTER_LINEAR, 0);
  ex("mip_triangle", "rgba_8x8.png", DEF, DEF, DEF, 0, D3DFMT_UNKNOWN, MAN, DEF, D3DX_FILTER_TRIANGLE, 0);
  ex("mip_none", "rgba_8x8.png", DEF, DEF, DEF, 0, D3DFMT_UNKNOWN, MAN, DEF, D3DX_FILTER_NONE, 0);
  ex("mip_box_dither", "rgba_8x8.png", DEF, DEF, DEF, 0, D3DFMT_UNKNOWN, MAN, DEF, D3DX_FILTER_BOX | D3DX_FILTER_DITHER, 0);
  ex("mip_zero", "rgba_8x8.png", DEF, DEF, DEF, 0, D3DFMT_UNKNOWN, MAN, DEF, 0, 0);
  ex("mip_bad", "rgba_8x8.png", DEF, DEF, DEF, 0, D3DFMT_UNKNOWN, MAN, DEF, 9, 0);
  ex("filter_zero", "rgba_8x8.png", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, MAN, 0, DEF, 0);
  ex("filter_bad", "rgba_8x8.png", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, MAN, 9, DEF, 0);
  ex("mips_1", "rgba_8x8.png", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("mips_2", "rgba_8x8.png", DEF, DEF, 2, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("mips_0", "rgba_8x8.png", DEF, DEF, 0, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("mips_9", "rgba_8x8.png", DEF, DEF, 9, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("mips_fromfile_png", "rgba_8x8.png", DEF, DEF, FF, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  /* formats */
  ex("fmt_r5g6b5", "rgba_8x8.png", DEF, DEF, 1, 0, D3DFMT_R5G6B5, MAN, DEF, DEF, 0);
  ex("fmt_a4r4g4b4", "rgba_8x8.png", DEF, DEF, 1, 0, D3DFMT_A4R4G4B4, MAN, DEF, DEF, 0);
  ex("fmt_a1r5g5b5", "rgba_8x8.png", DEF, DEF, 1, 0, D3DFMT_A1R5G5B5, MAN, DEF, DEF, 0);
  ex("fmt_x1r5g5b5", "rgba_8x8.png", DEF, DEF, 1, 0, D3DFMT_X1R5G5B5, MAN, DEF, DEF, 0);
  ex("fmt_l8", "rgba_8x8.png", DEF, DEF, 1, 0, D3DFMT_L8, MAN, DEF, DEF, 0);
  ex("fmt_a8l8", "rgba_8x8.png", DEF, DEF, 1, 0, D3DFMT_A8L8, MAN, DEF, DEF, 0);
  ex("fmt_a8", "rgba_8x8.png", DEF, DEF, 1, 0, D3DFMT_A8, MAN, DEF, DEF, 0);
  ex("fmt_x8r8g8b8", "rgba_8x8.png", DEF, DEF, 1, 0, D3DFMT_X8R8G8B8, MAN, DEF, DEF, 0);
  ex("fmt_dxt1", "rgba_8x8.png", DEF, DEF, 1, 0, D3DFMT_DXT1, MAN, DEF, DEF, 0);
  ex("fmt_dxt5", "rgba_8x8.png", DEF, DEF, 1, 0, D3DFMT_DXT5, MAN, DEF, DEF, 0);
  ex("fmt_r8g8b8", "rgba_8x8.png", DEF, DEF, 1, 0, D3DFMT_R8G8B8, MAN, DEF, DEF, 0);
  ex("fmt_p8", "pal_8x8.png", DEF, DEF, 1, 0, D3DFMT_P8, MAN, DEF, DEF, 0);
  ex("fmt_fromfile_png", "rgba_8x8.png", DEF, DEF, 1, 0, (D3DFORMAT)FF, MAN, DEF, DEF, 0);
  ex("fmt_fromfile_bmp24", "rgb24_8x8.bmp", DEF, DEF, 1, 0, (D3DFORMAT)FF, MAN, DEF, DEF, 0);
  ex("fmt_r5g6b5_from_rgb", "rgb24_8x8.bmp", DEF, DEF, 1, 0, D3DFMT_R5G6B5, MAN, DEF, DEF, 0);
  ex("fmt_r5g6b5_from_rgb_dither", "rgb24_8x8.bmp", DEF, DEF, 1, 0, D3DFMT_R5G6B5, MAN,
     D3DX_FILTER_NONE | D3DX_FILTER_DITHER, DEF, 0);
  ex("fmt_r5g6b5_from_rgb_none", "rgb24_8x8.bmp", DEF, DEF, 1, 0, D3DFMT_R5G6B5, MAN, D3DX_FILTER_NONE, DEF, 0);
  ex("dxt1_to_argb", "dxt1_8x8_mips.dds", DEF, DEF, FF, 0, ARGB, MAN, DEF, DEF, 0);
  ex("dxt3_to_argb", "dxt3_8x8_mips.dds", DEF, DEF, FF, 0, ARGB, MAN, DEF, DEF, 0);
  ex("dxt5_to_argb", "dxt5_8x8_mips.dds", DEF, DEF, FF, 0, ARGB, MAN, DEF, DEF, 0);
  ex("r5g6b5_to_argb", "r5g6b5_8x8_mips.dds", DEF, DEF, 1, 0, ARGB, MAN, DEF, DEF, 0);
  ex("a1r5g5b5_to_argb", "a1r5g5b5_8x8.dds", DEF, DEF, 1, 0, ARGB, MAN, DEF, DEF, 0);
  ex("a4r4g4b4_to_argb", "a4r4g4b4_8x8.dds", DEF, DEF, 1, 0, ARGB, MAN, DEF, DEF, 0);
  ex("l8_to_argb", "l8_8x8.dds", DEF, DEF, 1, 0, ARGB, MAN, DEF, DEF, 0);
  ex("a8_to_argb", "a8_8x8.dds", DEF, DEF, 1, 0, ARGB, MAN, DEF, DEF, 0);
  ex("a8l8_to_argb", "a8l8_8x8.dds", DEF, DEF, 1, 0, ARGB, MAN, DEF, DEF, 0);
  ex("grey_to_argb", "grey_8x8.png", DEF, DEF, 1, 0, ARGB, MAN, DEF, DEF, 0);
  ex("x8r8g8b8_to_argb", "x8r8g8b8_8x8.dds", DEF, DEF, 1, 0, ARGB, MAN, DEF, DEF, 0);
  /* DDS mip levels */
  ex("dds_mips_fromfile", "a8r8g8b8_8x8_mips.dds", DEF, DEF, FF, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("dds_mips_2", "a8r8g8b8_8x8_mips.dds", DEF, DEF, 2, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("dds_mips_to_4x4", "a8r8g8b8_8x8_mips.dds", 4, 4, DEF, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("dds_nomips_fromfile", "a8r8g8b8_8x8.dds", DEF, DEF, FF, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("dds_mips_box_regenerated", "a8r8g8b8_8x8_mips.dds", DEF, DEF, DEF, 0, D3DFMT_X8R8G8B8, MAN, DEF, DEF, 0);
  /* colour keys */
  ex("key_bmp_first_texel", "rgb24_8x8.bmp", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0xffffe422);
  ex("key_bmp_no_alpha", "rgb24_8x8.bmp", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0x00ffe422);
  ex("key_bmp_mips", "rgb24_8x8.bmp", DEF, DEF, DEF, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0xffffe422);
  ex("key_png_alpha", "rgba_8x8.png", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0x00000000);
  /* pools and usage */
  ex("pool_systemmem", "rgb24_8x8.bmp", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, D3DPOOL_SYSTEMMEM, DEF, DEF, 0);
  ex("pool_scratch", "rgb24_8x8.bmp", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, D3DPOOL_SCRATCH, DEF, DEF, 0);
  ex("pool_default", "rgb24_8x8.bmp", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, D3DPOOL_DEFAULT, DEF, DEF, 0);
  ex("pool_bad", "rgb24_8x8.bmp", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, (D3DPOOL)7, DEF, DEF, 0);
  ex("fmt_bad", "rgb24_8x8.bmp", DEF, DEF, 1, 0, (D3DFORMAT)12345, MAN, DEF, DEF, 0);
  ex("missing", "missing.bmp", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  ex("not_an_image", "not_an_image.txt", DEF, DEF, 1, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0);
  /* cube maps */
  excube("cube_default", "cube_a8r8g8b8_4_mips.dds", DEF, DEF, D3DFMT_UNKNOWN, DEF, DEF);
  excube("cube_fromfile", "cube_a8r8g8b8_4_mips.dds", DEF, FF, D3DFMT_UNKNOWN, DEF, DEF);
  excube("cube_1", "cube_a8r8g8b8_4_mips.dds", DEF, 1, D3DFMT_UNKNOWN, DEF, DEF);
  excube("cube_x8", "cube_a8r8g8b8_4_mips.dds", DEF, DEF, D3DFMT_X8R8G8B8, DEF, DEF);
  excube("cube_to_2", "cube_a8r8g8b8_4_mips.dds", 2, DEF, D3DFMT_UNKNOWN, DEF, DEF);
  excube("cube_from_2d", "rgb24_8x8.bmp", DEF, DEF, D3DFMT_UNKNOWN, DEF, DEF);
  {
    IDirect3DTexture9 *t = NULL;
    HRESULT hr = D3DXCreateTextureFromFileA(dev, path(data_dir, "cube_a8r8g8b8_4_mips.dds"), &t);
    finish("load2d:cube_a8r8g8b8_4_mips.dds", hr, (IDirect3DBaseTexture9 *)t, NULL);
  }

  /* in memory */
  {
    DWORD size;
    void *data = read_all("rgba_8x8.png", &size);
    IDirect3DTexture9 *t = NULL;
    IDirect3DCubeTexture9 *c = NULL;
    D3DXIMAGE_INFO info;
    HRESULT hr = D3DXCreateTextureFromFileInMemory(dev, data, size, &t);
    finish("memory:rgba_8x8.png", hr, (IDirect3DBaseTexture9 *)t, NULL);
    t = NULL;
    hr = D3DXCreateTextureFromFileInMemory(dev, data, 0, &t);
    finish("memory:size_0", hr, (IDirect3DBaseTexture9 *)t, NULL);
    t = NULL;
    hr = D3DXCreateTextureFromFileInMemory(dev, data, size / 2, &t);
    finish("memory:truncated_png", hr, (IDirect3DBaseTexture9 *)t, NULL);
    t = NULL;
    hr = D3DXCreateTextureFromFileInMemory(dev, NULL, size, &t);
    finish("memory:null_data", hr, (IDirect3DBaseTexture9 *)t, NULL);
    t = NULL;
    hr = D3DXCreateTextureFromFileInMemory(NULL, data, size, &t);
    finish("memory:null_device", hr, (IDirect3DBaseTexture9 *)t, NULL);
    t = NULL;
    hr = D3DXCreateTextureFromFileInMemoryEx(dev, data, size, NP2, NP2, 1, 0, D3DFMT_UNKNOWN, MAN, DEF, DEF, 0,
                                             &info, NULL, &t);
    finish("memoryex:rgba_8x8.png", hr, (IDirect3DBaseTexture9 *)t, &info);
    free(data);
    data = read_all("cube_a8r8g8b8_4_mips.dds", &size);
    hr = D3DXCreateCubeTextureFromFileInMemory(dev, data, size, &c);
    finish("memorycube:cube_a8r8g8b8_4_mips.dds", hr, (IDirect3DBaseTexture9 *)c, NULL);
    free(data);
    data = read_all("a8r8g8b8_8x8_mips.dds", &size);
    t = NULL;
    hr = D3DXCreateTextureFromFileInMemory(dev, data, size - 8, &t);
    finish("memory:truncated_dds", hr, (IDirect3DBaseTexture9 *)t, NULL);
    free(data);
    memset(&info, 0xcc, sizeof(info));
    hr = D3DXGetImageInfoFromFileA(path(data_dir, "rgb24_8x8.bmp"), NULL);
    printf("case getinfo_null_info %08lx\n", (unsigned long)hr);
    hr = D3DXGetImageInfoFromFileA(NULL, &info);
    printf("case getinfo_null_file %08lx\n", (unsigned long)hr);
    t = NULL;
    hr = D3DXCreateTextureFromFileA(NULL, path(data_dir, "rgb24_8x8.bmp"), &t);
    printf("case load_null_device %08lx\n", (unsigned long)hr);
    hr = D3DXCreateTextureFromFileA(dev, NULL, &t);
    printf("case load_null_file %08lx\n", (unsigned long)hr);
    hr = D3DXCreateTextureFromFileA(dev, path(data_dir, "rgb24_8x8.bmp"), NULL);
    printf("case load_null_out %08lx\n", (unsigned long)hr);
  }

  /* D3DXFilterTexture on an LCG pattern */
  filter("default", 8, 0, DEF);
  filter("box", 8, 0, D3DX_FILTER_BOX);
  filter("point", 8, 0, D3DX_FILTER_POINT);
  filter("linear", 8, 0, D3DX_FILTER_LINEAR);
  filter("triangle", 8, 0, D3DX_FILTER_TRIANGLE);
  filter("none", 8, 0, D3DX_FILTER_NONE);
  filter("zero", 8, 0, 0);
  filter("bad_9", 8, 0, 9);
  filter("src_1", 8, 1, DEF);
  filter("src_3", 8, 3, DEF);
  filter("src_4", 8, 4, DEF);
  filter("src_default", 8, DEF, DEF);
  filter("box_16", 16, 0, D3DX_FILTER_BOX);
  {
    HRESULT hr = D3DXFilterTexture(NULL, NULL, 0, DEF);
    printf("case filter:null %08lx\n", (unsigned long)hr);
  }

  /* D3DXSaveTextureToFile */
  save("saved_rgba.bmp", D3DXIFF_BMP, "rgba_8x8.png");
  save("saved_rgba.png", D3DXIFF_PNG, "rgba_8x8.png");
  save("saved_rgb.png", D3DXIFF_PNG, "rgb24_8x8.bmp");
  save("saved_rgba.dds", D3DXIFF_DDS, "rgba_8x8.png");
  save("saved_dxt1.dds", D3DXIFF_DDS, "dxt1_8x8_mips.dds");
  save("saved_cube_as_2d.dds", D3DXIFF_DDS, "cube_a8r8g8b8_4_mips.dds");
  save("saved_rgba.tga", D3DXIFF_TGA, "rgba_8x8.png");
  save("saved_rgba.jpg", D3DXIFF_JPG, "rgba_8x8.png");
  save("saved_rgba.ppm", D3DXIFF_PPM, "rgba_8x8.png");
  save("saved_rgba.bad", (D3DXIMAGE_FILEFORMAT)99, "rgba_8x8.png");
  {
    IDirect3DCubeTexture9 *c = NULL;
    HRESULT hr = D3DXCreateCubeTextureFromFileA(dev, path(data_dir, "cube_a8r8g8b8_4_mips.dds"), &c);
    D3DXIMAGE_INFO info;
    if (SUCCEEDED(hr)) hr = D3DXSaveTextureToFileA(path(save_dir, "saved_cube.dds"), D3DXIFF_DDS, (IDirect3DBaseTexture9 *)c, NULL);
    if (c) IDirect3DCubeTexture9_Release(c);
    printf("case save:saved_cube.dds %08lx\n", (unsigned long)hr);
    if (SUCCEEDED(hr) && SUCCEEDED(D3DXGetImageInfoFromFileA(path(save_dir, "saved_cube.dds"), &info))) info_line(&info);
    hr = D3DXSaveTextureToFileA(path(save_dir, "saved_null.bmp"), D3DXIFF_BMP, NULL, NULL);
    printf("case save:null_texture %08lx\n", (unsigned long)hr);
  }
  printf("done\n");
  return 0;
}
