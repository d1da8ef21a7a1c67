/* The wind environment from C (turb-capi): created from JSON and from the C struct, stepped
 * along a climb from hover, reset, and an error shown. Prints time,u,v,w,p,q,r (ft/s,
 * rad/s, body axes) of the JSON handle with 17 significant digits; `cargo run -p turb-capi
 * --example reference` prints the same from the Rust library (.ci/run compares them).
 *
 *   cc examples/c/wind.c -I turb-capi/include -L target/debug -lturb_capi -o wind
 *   LD_LIBRARY_PATH=target/debug ./wind > wind.csv
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "turb_capi.h"

static const char *CONFIG =
    "{\"model\": \"von-karman\", \"w20_ft_s\": 20.0, \"span_ft\": 30.0, "
    "\"wind_from_deg\": 45.0, \"shear\": \"log\", \"method\": \"exact\", \"seed\": 9, "
    "\"dt_s\": 0.02}";

enum { STEPS = 2000 };

/* The flight state of step k: a climb from hover at 10 ft to 400 ft and 60 ft/s. */
static TurbFlightState state_at(int k) {
    double x = (double)k / STEPS;
    TurbFlightState s = {10.0 + 390.0 * x, 60.0 * x, 0.3 * sin(3.0 * x), -0.05 * x, 1.5 * x};
    return s;
}

static int fail(const char *what, int code) {
    fprintf(stderr, "%s failed (%d): %s\n", what, code, turb_last_error());
    return 1;
}

int main(void) {
    TurbWind *wind = NULL;
    int code = turb_wind_new_json(CONFIG, &wind);
    if (code != TURB_OK) return fail("turb_wind_new_json", code);

    double out[TURB_WIND_OUTPUTS];
    double first[TURB_WIND_OUTPUTS];
    printf("time,u,v,w,p,q,r\n");
    for (int k = 0; k < STEPS; k++) {
        TurbFlightState s = state_at(k);
        code = turb_wind_step(wind, &s, out, TURB_WIND_OUTPUTS);
        if (code != TURB_OK) return fail("turb_wind_step", code);
        if (k == 0)
            for (int i = 0; i < TURB_WIND_OUTPUTS; i++) first[i] = out[i];
        printf("%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", k * 0.02, out[0], out[1],
               out[2], out[3], out[4], out[5]);
    }

    /* a reset with the same seed starts the same record again */
    code = turb_wind_reset(wind, 9);
    if (code != TURB_OK) return fail("turb_wind_reset", code);
    TurbFlightState s0 = state_at(0);
    code = turb_wind_step(wind, &s0, out, TURB_WIND_OUTPUTS);
    if (code != TURB_OK) return fail("turb_wind_step", code);
    for (int i = 0; i < TURB_WIND_OUTPUTS; i++)
        if (out[i] != first[i]) {
            fprintf(stderr, "the reset did not repeat the record\n");
            return 1;
        }
    turb_wind_free(wind);

    /* the common case as a C struct, and a bad state: an error code and its message */
    TurbWindSettings settings = {TURB_DRYDEN, 15.0, 26.0, NAN, 0.0, 0.01, 3};
    code = turb_wind_new(&settings, &wind);
    if (code != TURB_OK) return fail("turb_wind_new", code);
    TurbFlightState below = {-5.0, 10.0, 0.0, 0.0, 0.0};
    code = turb_wind_step(wind, &below, out, TURB_WIND_OUTPUTS);
    if (code != TURB_ERR_STATE) {
        fprintf(stderr, "a negative height was accepted (%d)\n", code);
        return 1;
    }
    fprintf(stderr, "expected error: %s\n", turb_last_error());
    turb_wind_free(wind);

    /* a bad configuration: no handle, an error code and a message naming the key */
    code = turb_wind_new_json("{\"model\": \"dryden\", \"w20\": 3}", &wind);
    if (code != TURB_ERR_CONFIG || wind != NULL) {
        fprintf(stderr, "a bad configuration was accepted (%d)\n", code);
        return 1;
    }
    fprintf(stderr, "expected error: %s\n", turb_last_error());

    /* the correlated field at four rotor hubs (ft, body axes), streamed in frames of a
       20.48 s overlap-add block (short, so the example runs quickly under valgrind) */
    static const double hubs[12] = {8.8, 8.8, 0.0, 8.8, -8.8, 0.0, -8.8, -8.8, 0.0, -8.8, 8.8, 0.0};
    TurbField *field = NULL;
    code = turb_field_new_json(
        "{\"model\": \"von-karman\", \"altitude_ft\": 30.0, \"w20_ft_s\": 15.0, "
        "\"airspeed_ft_s\": 15.0, \"span_ft\": 17.6, \"seed\": 2, \"dt_s\": 0.01, "
        "\"block_s\": 20.48}",
        hubs, 4, &field);
    if (code != TURB_OK) return fail("turb_field_new_json", code);
    size_t channels = turb_field_channels(field);
    double *frames = malloc(100 * channels * sizeof(double));
    if (frames == NULL) return 1;
    double sum2 = 0.0;
    for (int block = 0; block < 20; block++) {
        code = turb_field_fill(field, frames, 100, 100 * channels);
        if (code != TURB_OK) return fail("turb_field_fill", code);
        for (size_t i = 0; i < 100 * channels; i++) sum2 += frames[i] * frames[i];
    }
    fprintf(stderr, "field: %zu channels, rms over 2000 frames %.3f ft/s\n", channels,
            sqrt(sum2 / (2000.0 * channels)));
    free(frames);
    turb_field_free(field);
    return 0;
}
