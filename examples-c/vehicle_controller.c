/* One vehicle's controller inside a vehicle-software loop. Each vehicle runs
 * its own AuvfAgent, fed only its own state and sonar contacts, the
 * broadcasts the others sent this period and (controller.share_contacts)
 * the contacts they measured (here exchanged through arrays, standing in
 * for the acoustic modem). The same scenario is also run by an
 * AuvfFormation; the program checks that both give bit-identical commands.
 *
 *   vehicle_controller SCENARIO.toml [PERIODS] */
#include "auv_formation.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_VEHICLES 16
#define MAX_CONTACTS 64

static int fail(AuvfStatus st, const char *what) {
    char msg[512];
    auvf_last_error(msg, sizeof msg, NULL);
    fprintf(stderr, "%s: %s: %s\n", what, auvf_status_name(st), msg);
    return 1;
}

#define TRY(call)                                  \
    do {                                           \
        AuvfStatus st_ = (call);                   \
        if (st_ != AUVF_STATUS_OK) {               \
            rc = fail(st_, #call);                 \
            goto done;                             \
        }                                          \
    } while (0)

int main(int argc, char **argv) {
    AuvfPlant *plant = NULL;
    AuvfFormation *reference = NULL;
    AuvfAgent *agents[MAX_VEHICLES] = {0};
    AuvfBroadcast inbox[MAX_VEHICLES];
    static AuvfContact contacts[MAX_VEHICLES][MAX_CONTACTS];
    size_t ncs[MAX_VEHICLES] = {0};
    AuvfVehicleState vs;
    AuvfAgentReport rep;
    AuvfRunSettings rs;
    double cmd[5], ref[5];
    size_t n = 0, i, j, k, periods, mismatches = 0;
    int rc = 0;
    AuvfStatus st;

    if (argc < 2) {
        fprintf(stderr, "usage: %s SCENARIO.toml [PERIODS]\n", argv[0]);
        return 2;
    }
    periods = argc > 2 ? (size_t)atol(argv[2]) : 40;
    TRY(auvf_plant_new_from_file(argv[1], &plant));
    TRY(auvf_formation_new_from_file(argv[1], &reference));
    TRY(auvf_plant_vehicle_count(plant, &n));
    TRY(auvf_plant_run_settings(plant, &rs));
    if (n > MAX_VEHICLES) {
        fprintf(stderr, "too many vehicles\n");
        rc = 1;
        goto done;
    }
    for (i = 0; i < n; ++i) TRY(auvf_agent_new_from_file(argv[1], i, &agents[i]));

    /* Wrong order is reported, not crashed on: no broadcast before a measurement. */
    st = auvf_agent_broadcast(agents[0], &inbox[0]);
    if (st != AUVF_STATUS_INVALID_STATE) {
        fprintf(stderr, "expected INVALID_STATE, got %s\n", auvf_status_name(st));
        rc = 1;
        goto done;
    }

    for (k = 0; k < periods; ++k) {
        double t = (double)k * rs.control_period;
        /* Each vehicle: measure, then broadcast. */
        for (i = 0; i < n; ++i) {
            TRY(auvf_plant_vehicle_state(plant, i, &vs));
            TRY(auvf_plant_sonar_contacts(plant, i, contacts[i], MAX_CONTACTS, &ncs[i]));
            TRY(auvf_agent_observe(agents[i], t, &vs, contacts[i], ncs[i]));
            TRY(auvf_formation_observe(reference, i, t, &vs, contacts[i], ncs[i]));
            TRY(auvf_agent_broadcast(agents[i], &inbox[i]));
        }
        /* Each vehicle: add the contacts the others sent, in vehicle order. */
        for (i = 0; i < n; ++i)
            for (j = 0; j < n; ++j)
                if (j != i && ncs[j] > 0)
                    TRY(auvf_agent_share_contacts(agents[i], t, contacts[j], ncs[j]));
        /* Each vehicle: plan with what it received, command its thrusters. */
        TRY(auvf_formation_step(reference));
        for (i = 0; i < n; ++i) {
            TRY(auvf_agent_solve(agents[i], inbox, n));
            TRY(auvf_agent_command(agents[i], cmd));
            TRY(auvf_formation_command(reference, i, ref));
            if (memcmp(cmd, ref, sizeof cmd) != 0) ++mismatches;
            TRY(auvf_plant_set_command(plant, i, cmd));
        }
        TRY(auvf_plant_advance(plant, rs.control_period));
        if (k % 10 == 0) {
            TRY(auvf_agent_report(agents[0], &rep));
            TRY(auvf_plant_vehicle_state(plant, 0, &vs));
            printf("t=%5.1f s  leader at (%7.2f, %6.2f, %7.2f)  P=%zu  J=%.4g  %.2f ms\n", t, vs.eta[0],
                   vs.eta[1], vs.eta[2], rep.window, rep.cost, rep.elapsed_s * 1e3);
        }
    }
    printf("%zu periods, %zu vehicles: %zu command mismatches against the formation\n", periods, n,
           mismatches);
    if (mismatches != 0) rc = 1;
done:
    for (i = 0; i < MAX_VEHICLES; ++i) auvf_agent_free(agents[i]);
    auvf_formation_free(reference);
    auvf_plant_free(plant);
    return rc;
}
