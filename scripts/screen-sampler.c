/* Captures the X root window every PERIOD milliseconds until the file STOP exists; for each capture
 * prints "N SECONDS COLOURS HASH" (distinct colours, counted up to 4096; a hash of the pixels) and
 * writes OUT/NNN.ppm at half size. For scripts/measure-handover: import and xwd take 250-450 ms a
 * capture on a loaded machine, too slow to see a 0.3 s gap. Build: cc -O2 screen-sampler.c -lX11 */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static double seconds(void) {
    struct timespec t;
    clock_gettime(CLOCK_REALTIME, &t);
    return (double)t.tv_sec + t.tv_nsec * 1e-9;
}

/* A hash of the pixels (FNV-1a over a sparse grid): equal captures, equal hashes. */
static unsigned long hashOf(const XImage* im) {
    unsigned long h = 1469598103934665603ul;
    for (int y = 0; y < im->height; y += 3)
        for (int x = 0; x < im->width; x += 3)
            h = (h ^ XGetPixel((XImage*)im, x, y)) * 1099511628211ul;
    return h;
}

/* Distinct pixel values, up to `cap`, by a small open-addressing set. */
static int distinct(const XImage* im, int cap) {
    enum { size = 8192 };
    static unsigned long seen[size];
    static unsigned char used[size];
    memset(used, 0, sizeof used);
    int n = 0;
    for (int y = 0; y < im->height; ++y)
        for (int x = 0; x < im->width; ++x) {
            const unsigned long p = XGetPixel((XImage*)im, x, y) & 0xffffff;
            unsigned h = (unsigned)((p * 2654435761u) % size);
            while (used[h] && seen[h] != p) h = (h + 1) % size;
            if (used[h]) continue;
            used[h] = 1, seen[h] = p;
            if (++n >= cap) return n;
        }
    return n;
}

static void writeHalf(const XImage* im, const char* path) {
    FILE* f = fopen(path, "wb");
    if (!f) return;
    fprintf(f, "P6\n%d %d\n255\n", im->width / 2, im->height / 2);
    for (int y = 0; y + 1 < im->height; y += 2)
        for (int x = 0; x + 1 < im->width; x += 2) {
            const unsigned long p = XGetPixel((XImage*)im, x, y);
            const unsigned char rgb[3] = {(unsigned char)(p >> 16), (unsigned char)(p >> 8),
                                          (unsigned char)p};
            fwrite(rgb, 1, 3, f);
        }
    fclose(f);
}

int main(int argc, char** argv) {
    if (argc != 4) {
        fprintf(stderr, "usage: screen-sampler PERIOD_MS STOP_FILE OUT_DIR\n");
        return 2;
    }
    const int period = atoi(argv[1]);
    Display* d = XOpenDisplay(NULL);
    if (!d) return 1;
    const Window root = DefaultRootWindow(d);
    XWindowAttributes a;
    XGetWindowAttributes(d, root, &a);
    struct stat st;
    for (int n = 1; stat(argv[2], &st) != 0; ++n) {
        const double t = seconds();
        XImage* im =
            XGetImage(d, root, 0, 0, (unsigned)a.width, (unsigned)a.height, AllPlanes, ZPixmap);
        if (!im) return 1;
        char path[4096];
        snprintf(path, sizeof path, "%s/%03d.ppm", argv[3], n);
        writeHalf(im, path);
        printf("%d %.3f %d %016lx\n", n, t, distinct(im, 4096), hashOf(im));
        fflush(stdout);
        XDestroyImage(im);
        const double spent = seconds() - t;
        if (spent * 1000 < period) usleep((useconds_t)((period - spent * 1000) * 1000));
    }
    XCloseDisplay(d);
    return 0;
}
