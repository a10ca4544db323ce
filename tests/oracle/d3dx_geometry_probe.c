/* D3DX geometry probe for a real D3DX 9: seeded inputs through D3DXPlane*, D3DXMatrixReflect/Shadow,
 * D3DXVec3Project/Unproject(Array), D3DXComputeBoundingBox/Sphere, D3DXBoxBoundProbe, D3DXSphereBoundProbe,
 * D3DXIntersectTri, D3DXIntersect and D3DXFresnelTerm. Each line is "<function> <inputs> ; <outputs>", every
 * float as the hex of its bits, integers in hex too. Built and run by tests/oracle/run_d3dx_geometry_probe.py;
 * its output, tests/oracle/d3dx_geometry_probe.txt, is read by tests/test_d3dx_geometry.py. */
#include <windows.h>
#include <d3d9.h>
#include <d3dx9.h>
#include <stdio.h>
#include <string.h>

static unsigned int seed = 12345u;
static unsigned int next(void) { seed = seed * 1664525u + 1013904223u; return seed >> 8; }
static float uniform(float lo, float hi) { return lo + (hi - lo) * (float)next() / 16777216.0f; }
static float coord(void) {
  unsigned int k = next() % 16;
  if (k == 0) return 0.0f;
  if (k == 1) return (float)((int)(next() % 9) - 4);
  return uniform(-10.0f, 10.0f);
}
static void vec3(D3DXVECTOR3 *v) { v->x = coord(); v->y = coord(); v->z = coord(); }

static void f(float x) { unsigned int u; memcpy(&u, &x, 4); printf(" %08x", u); }
static void v3(const D3DXVECTOR3 *v) { f(v->x); f(v->y); f(v->z); }
static void v4(const D3DXVECTOR4 *v) { f(v->x); f(v->y); f(v->z); f(v->w); }
static void pl(const D3DXPLANE *p) { f(p->a); f(p->b); f(p->c); f(p->d); }
static void mat(const D3DXMATRIX *m) { int i; for (i = 0; i < 16; i++) f(((const float *)m)[i]); }
static void vp(const D3DVIEWPORT9 *v) { printf(" %lx %lx %lx %lx", v->X, v->Y, v->Width, v->Height); f(v->MinZ); f(v->MaxZ); }
static void sep(void) { printf(" ;"); }
static void end(void) { printf("\n"); }

static void plane(D3DXPLANE *p) {
  p->a = coord(); p->b = coord(); p->c = coord(); p->d = coord();
  if (next() % 10 == 0) p->a = p->b = p->c = 0.0f;
}

static void random_matrix(D3DXMATRIX *m) { int i; for (i = 0; i < 16; i++) ((float *)m)[i] = coord(); }

/* A camera: world (rotation, scale, translation), LookAtLH view, PerspectiveFovLH projection. */
static void camera(D3DXMATRIX *world, D3DXMATRIX *view, D3DXMATRIX *proj) {
  D3DXMATRIX r, s, t;
  D3DXVECTOR3 eye, at, up = {0.0f, 1.0f, 0.0f};
  D3DXMatrixRotationYawPitchRoll(&r, uniform(-3, 3), uniform(-3, 3), uniform(-3, 3));
  D3DXMatrixScaling(&s, uniform(0.5f, 2), uniform(0.5f, 2), uniform(0.5f, 2));
  D3DXMatrixTranslation(&t, coord(), coord(), coord());
  D3DXMatrixMultiply(world, &r, &s);
  D3DXMatrixMultiply(world, world, &t);
  eye.x = uniform(-20, 20); eye.y = uniform(-20, 20); eye.z = uniform(-20, -5);
  at.x = uniform(-2, 2); at.y = uniform(-2, 2); at.z = uniform(-2, 2);
  D3DXMatrixLookAtLH(view, &eye, &at, &up);
  D3DXMatrixPerspectiveFovLH(proj, uniform(0.3f, 2.0f), uniform(0.5f, 2.0f), uniform(0.1f, 2.0f), uniform(50, 1000));
}

static void viewport(D3DVIEWPORT9 *v) {
  v->X = next() % 100; v->Y = next() % 100; v->Width = 1 + next() % 1024; v->Height = 1 + next() % 768;
  v->MinZ = (next() % 4 == 0) ? uniform(0, 0.5f) : 0.0f; v->MaxZ = (next() % 4 == 0) ? uniform(0.5f, 1) : 1.0f;
}

int main(void) {
  int i, j;
  WNDCLASSA wc;
  HWND window;
  IDirect3D9 *d3d;
  IDirect3DDevice9 *dev = NULL;
  D3DPRESENT_PARAMETERS pp;

  for (i = 0; i < 300; i++) {  /* planes */
    D3DXVECTOR3 a, b, c, n;
    D3DXPLANE p, q;
    D3DXVECTOR4 w;
    D3DXMATRIX m;
    vec3(&a); vec3(&b); vec3(&c);
    if (i % 10 == 0) { c.x = a.x + 2 * (b.x - a.x); c.y = a.y + 2 * (b.y - a.y); c.z = a.z + 2 * (b.z - a.z); }
    if (i % 25 == 1) b = a;
    D3DXPlaneFromPoints(&p, &a, &b, &c);
    printf("D3DXPlaneFromPoints"); v3(&a); v3(&b); v3(&c); sep(); pl(&p); end();
    vec3(&n);
    D3DXPlaneFromPointNormal(&p, &a, &n);
    printf("D3DXPlaneFromPointNormal"); v3(&a); v3(&n); sep(); pl(&p); end();
    plane(&p);
    D3DXPlaneNormalize(&q, &p);
    printf("D3DXPlaneNormalize"); pl(&p); sep(); pl(&q); end();
    w.x = coord(); w.y = coord(); w.z = coord(); w.w = (i % 3 == 0) ? 0.0f : (i % 3 == 1) ? 1.0f : coord();
    printf("D3DXPlaneDot"); pl(&p); v4(&w); sep(); f(D3DXPlaneDot(&p, &w)); f(D3DXPlaneDotCoord(&p, &w));
    f(D3DXPlaneDotNormal(&p, &w)); end();
    if (i % 5 == 0) {  /* parallel: b - a orthogonal to the normal */
      D3DXVECTOR3 r, d;
      vec3(&r);
      D3DXVec3Cross(&d, (D3DXVECTOR3 *)&p, &r);
      if (i % 10 == 0) d.x = d.y = d.z = 0.0f;
      b.x = a.x + d.x; b.y = a.y + d.y; b.z = a.z + d.z;
    }
    memset(&n, 0xcc, sizeof(n));
    printf("D3DXPlaneIntersectLine"); pl(&p); v3(&a); v3(&b); sep();
    printf(" %x", D3DXPlaneIntersectLine(&n, &p, &a, &b) != NULL); v3(&n); end();
    random_matrix(&m);
    D3DXPlaneTransform(&q, &p, &m);
    printf("D3DXPlaneTransform"); pl(&p); mat(&m); sep(); pl(&q); end();
    D3DXMatrixReflect(&m, &p);
    printf("D3DXMatrixReflect"); pl(&p); sep(); mat(&m); end();
    w.w = (i % 2) ? 1.0f : 0.0f;
    D3DXMatrixShadow(&m, &w, &p);
    printf("D3DXMatrixShadow"); v4(&w); pl(&p); sep(); mat(&m); end();
  }

  for (i = 0; i < 300; i++) {  /* projection */
    D3DXMATRIX world, view, proj, *pw, *pv, *pj;
    D3DVIEWPORT9 v;
    D3DXVECTOR3 a, o;
    unsigned int nulls = (i % 8 == 7) ? next() % 16 : 0;
    camera(&world, &view, &proj);
    if (i % 50 == 3) memset(&world, 0, sizeof(world));  /* singular */
    viewport(&v);
    vec3(&a);
    pw = (nulls & 1) ? NULL : &world; pv = (nulls & 2) ? NULL : &view; pj = (nulls & 4) ? NULL : &proj;
    D3DXVec3Project(&o, &a, (nulls & 8) ? NULL : &v, pj, pv, pw);
    printf("D3DXVec3Project %x", nulls); v3(&a); vp(&v); mat(&proj); mat(&view); mat(&world); sep(); v3(&o); end();
    a.x = uniform(-50, 1100); a.y = uniform(-50, 800); a.z = (i % 6 == 0) ? 0.0f : (i % 6 == 1) ? 1.0f : uniform(-0.5f, 1.5f);
    if (i % 20 == 2) {  /* w = 0: the screen z where the inverse's w column vanishes */
      a.z = v.MinZ + (proj._33 == 0.0f ? 0.0f : (-proj._43 / proj._33) * 0.0f);
    }
    D3DXVec3Unproject(&o, &a, (nulls & 8) ? NULL : &v, pj, pv, pw);
    printf("D3DXVec3Unproject %x", nulls); v3(&a); vp(&v); mat(&proj); mat(&view); mat(&world); sep(); v3(&o); end();
  }

  for (i = 0; i < 20; i++) {  /* arrays, input stride 16, output stride 20 */
    float in[4 * 8], out[5 * 8];
    D3DXMATRIX world, view, proj;
    D3DVIEWPORT9 v;
    camera(&world, &view, &proj);
    viewport(&v);
    for (j = 0; j < 4 * 8; j++) in[j] = (i % 2) ? uniform(0, 600) : coord();
    memset(out, 0, sizeof(out));
    if (i % 2) D3DXVec3UnprojectArray((D3DXVECTOR3 *)out, 20, (D3DXVECTOR3 *)in, 16, &v, &proj, &view, &world, 8);
    else D3DXVec3ProjectArray((D3DXVECTOR3 *)out, 20, (D3DXVECTOR3 *)in, 16, &v, &proj, &view, &world, 8);
    printf((i % 2) ? "D3DXVec3UnprojectArray" : "D3DXVec3ProjectArray");
    for (j = 0; j < 4 * 8; j++) f(in[j]);
    vp(&v); mat(&proj); mat(&view); mat(&world); sep();
    for (j = 0; j < 5 * 8; j++) f(out[j]);
    end();
  }

  for (i = 0; i < 100; i++) {  /* bounds: n positions every 16 bytes */
    float data[4 * 40];
    D3DXVECTOR3 lo, hi, center;
    float radius;
    unsigned int n = 1 + next() % 40;
    HRESULT hr1, hr2;
    for (j = 0; j < 4 * 40; j++) data[j] = (i % 7 == 0 && j % 5 == 0) ? -0.0f : coord();
    hr1 = D3DXComputeBoundingBox((D3DXVECTOR3 *)data, n, 16, &lo, &hi);
    hr2 = D3DXComputeBoundingSphere((D3DXVECTOR3 *)data, n, 16, &center, &radius);
    printf("D3DXComputeBounds %x", n); for (j = 0; j < 4 * (int)n; j++) f(data[j]);
    sep(); printf(" %lx", hr1); v3(&lo); v3(&hi); printf(" %lx", hr2); v3(&center); f(radius); end();
  }

  for (i = 0; i < 400; i++) {  /* box and sphere probes */
    D3DXVECTOR3 lo, hi, pos, dir, c;
    float r;
    vec3(&lo); vec3(&hi); vec3(&pos); vec3(&dir);
    if (lo.x > hi.x) { r = lo.x; lo.x = hi.x; hi.x = r; }
    if (lo.y > hi.y) { r = lo.y; lo.y = hi.y; hi.y = r; }
    if (lo.z > hi.z) { r = lo.z; lo.z = hi.z; hi.z = r; }
    if (i % 4 == 0) { dir.x = (lo.x + hi.x) / 2 - pos.x; dir.y = (lo.y + hi.y) / 2 - pos.y; dir.z = (lo.z + hi.z) / 2 - pos.z; }
    if (i % 9 == 0) dir.y = 0.0f;
    printf("D3DXBoxBoundProbe"); v3(&lo); v3(&hi); v3(&pos); v3(&dir); sep(); printf(" %x", D3DXBoxBoundProbe(&lo, &hi, &pos, &dir)); end();
    vec3(&c); r = uniform(0, 6);
    if (i % 10 == 0) { pos.x = c.x + r; pos.y = c.y; pos.z = c.z; }  /* on the surface */
    if (i % 10 == 1) { pos.x = c.x + r; pos.y = c.y + 3; pos.z = c.z; dir.x = 0; dir.y = -1; dir.z = 0; }  /* tangent */
    if (i % 10 == 2) { pos = c; }
    if (i % 10 == 3) { dir.x = c.x - pos.x; dir.y = c.y - pos.y; dir.z = c.z - pos.z; }
    printf("D3DXSphereBoundProbe"); v3(&c); f(r); v3(&pos); v3(&dir); sep(); printf(" %x", D3DXSphereBoundProbe(&c, r, &pos, &dir)); end();
  }

  for (i = 0; i < 400; i++) {  /* triangles */
    D3DXVECTOR3 p0, p1, p2, pos, dir;
    float u = 0.0f, v = 0.0f, dist = 0.0f;
    BOOL hit;
    vec3(&p0); vec3(&p1); vec3(&p2); vec3(&pos);
    if (i % 2 == 0) {  /* aimed at a point of the triangle (or just outside) */
      float a = uniform(-0.2f, 1.0f), b = uniform(-0.2f, 1.0f);
      dir.x = p0.x + a * (p1.x - p0.x) + b * (p2.x - p0.x) - pos.x;
      dir.y = p0.y + a * (p1.y - p0.y) + b * (p2.y - p0.y) - pos.y;
      dir.z = p0.z + a * (p1.z - p0.z) + b * (p2.z - p0.z) - pos.z;
      if (i % 8 == 0) { dir.x = -dir.x; dir.y = -dir.y; dir.z = -dir.z; }
    } else vec3(&dir);
    if (i % 10 == 1) { D3DXVECTOR3 e1, e2; D3DXVec3Subtract(&e1, &p1, &p0); D3DXVec3Subtract(&e2, &p2, &p0); dir.x = e1.x + e2.x; dir.y = e1.y + e2.y; dir.z = e1.z + e2.z; }
    hit = D3DXIntersectTri(&p0, &p1, &p2, &pos, &dir, &u, &v, &dist);
    printf("D3DXIntersectTri"); v3(&p0); v3(&p1); v3(&p2); v3(&pos); v3(&dir); sep(); printf(" %x", hit); f(u); f(v); f(dist); end();
  }

  for (i = 0; i < 200; i++) {
    float c = (i % 3 == 0) ? uniform(-1, 2) : uniform(0, 1), n = (i % 4 == 0) ? uniform(0, 1) : uniform(1, 3);
    printf("D3DXFresnelTerm"); f(c); f(n); sep(); f(D3DXFresnelTerm(c, n)); end();
  }

  memset(&wc, 0, sizeof(wc));
  wc.lpfnWndProc = DefWindowProcA;
  wc.lpszClassName = "probe";
  RegisterClassA(&wc);
  window = CreateWindowA("probe", "probe", WS_OVERLAPPEDWINDOW, 0, 0, 64, 64, 0, 0, 0, 0);
  d3d = Direct3DCreate9(D3D_SDK_VERSION);
  memset(&pp, 0, sizeof(pp));
  pp.Windowed = TRUE;
  pp.SwapEffect = D3DSWAPEFFECT_DISCARD;
  pp.BackBufferWidth = 64;
  pp.BackBufferHeight = 64;
  pp.BackBufferFormat = D3DFMT_X8R8G8B8;
  pp.hDeviceWindow = window;
  if (FAILED(IDirect3D9_CreateDevice(d3d, 0, D3DDEVTYPE_HAL, window, D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, &dev))) {
    printf("setup failed\n");
    return 1;
  }
  for (i = 0; i < 30; i++) {  /* D3DXIntersect on a mesh of random triangles */
    ID3DXMesh *mesh = NULL;
    float *verts;
    WORD *indices;
    D3DXVECTOR3 pos, dir;
    BOOL hit = 0xcc;
    DWORD face = 0xcccccccc, count = 0xcccccccc;
    float u = 0, v = 0, dist = 0;
    ID3DXBuffer *all = NULL;
    HRESULT hr;
    unsigned int nv = 3 + next() % 30, nf = 1 + next() % 20;
    D3DXCreateMeshFVF(nf, nv, D3DXMESH_MANAGED, D3DFVF_XYZ | D3DFVF_NORMAL, dev, &mesh);
    mesh->lpVtbl->LockVertexBuffer(mesh, 0, (void **)&verts);
    printf("D3DXIntersect %x %x", nv, nf);
    for (j = 0; j < (int)nv; j++) {
      verts[6 * j] = uniform(-3, 3); verts[6 * j + 1] = uniform(-3, 3); verts[6 * j + 2] = uniform(-3, 3);
      verts[6 * j + 3] = verts[6 * j + 4] = verts[6 * j + 5] = 0.0f;
      f(verts[6 * j]); f(verts[6 * j + 1]); f(verts[6 * j + 2]);
    }
    mesh->lpVtbl->UnlockVertexBuffer(mesh);
    mesh->lpVtbl->LockIndexBuffer(mesh, 0, (void **)&indices);
    for (j = 0; j < 3 * (int)nf; j++) { indices[j] = next() % nv; printf(" %x", indices[j]); }
    mesh->lpVtbl->UnlockIndexBuffer(mesh);
    pos.x = uniform(-5, 5); pos.y = uniform(-5, 5); pos.z = -10.0f;
    dir.x = uniform(-0.3f, 0.3f); dir.y = uniform(-0.3f, 0.3f); dir.z = 1.0f;
    v3(&pos); v3(&dir); sep();
    hr = D3DXIntersect((ID3DXBaseMesh *)mesh, &pos, &dir, &hit, &face, &u, &v, &dist, &all, &count);
    printf(" %lx %x %lx", hr, hit, face); f(u); f(v); f(dist); printf(" %lx", count);
    if (SUCCEEDED(hr) && all) {
      D3DXINTERSECTINFO *info = all->lpVtbl->GetBufferPointer(all);
      for (j = 0; j < (int)count; j++) { printf(" %lx", info[j].FaceIndex); f(info[j].U); f(info[j].V); f(info[j].Dist); }
    }
    /* Wine's D3DXIntersect is not implemented (E_NOTIMPL): D3DXIntersectTri over every face stands in */
    printf(" ;");
    for (j = 0; j < (int)nf; j++) {
      float tu, tv, td;
      D3DXVECTOR3 *q = (D3DXVECTOR3 *)verts;
      mesh->lpVtbl->LockVertexBuffer(mesh, D3DLOCK_READONLY, (void **)&verts);
      mesh->lpVtbl->LockIndexBuffer(mesh, D3DLOCK_READONLY, (void **)&indices);
      q = (D3DXVECTOR3 *)verts;
      if (D3DXIntersectTri((D3DXVECTOR3 *)(verts + 6 * indices[3 * j]), (D3DXVECTOR3 *)(verts + 6 * indices[3 * j + 1]),
                           (D3DXVECTOR3 *)(verts + 6 * indices[3 * j + 2]), &pos, &dir, &tu, &tv, &td)) {
        printf(" %x", j); f(tu); f(tv); f(td);
      }
      (void)q;
      mesh->lpVtbl->UnlockIndexBuffer(mesh);
      mesh->lpVtbl->UnlockVertexBuffer(mesh);
    }
    end();
    if (all) all->lpVtbl->Release(all);
    mesh->lpVtbl->Release(mesh);
  }
  fflush(stdout);
  IDirect3DDevice9_Release(dev);
  IDirect3D9_Release(d3d);
  return 0;
}
