/* A program outside the project, built against the installed library. */
#include <stdio.h>

#include <eggcontact.h>

int main(void) {
    egg_shape s;
    egg_pose q1 = {0.0, 0.0, 0.0}, q2 = {1.9, 0.0, 3.14159265358979};
    egg_contact c;
    if (egg_shape_init(&s, 1.0, 0.5, 0.4) != EGG_OK) return 1;
    if (egg_contact_query(&s, &q1, &s, &q2, NULL, &c) != EGG_OK || !c.touching) return 1;
    printf("consumer: eggcontact %s, overlap %.6f\n", egg_version_string(), c.overlap);
    return 0;
}
