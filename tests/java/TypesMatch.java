// The Java types lcm-spy decodes with (build/generated/java/tactus_lcm.jar) against the
// package's Python ones: the same fingerprint for every type, and a status that Python
// encoded decodes in Java with its fields. Run by tests/apps/java_types_test.sh.
import java.io.DataInputStream;
import java.io.FileInputStream;

public class TypesMatch {
  public static void main(String[] args) throws Exception {
    System.out.println("command_t " + tactus_lcm.command_t.LCM_FINGERPRINT);
    System.out.println("command_ack_t " + tactus_lcm.command_ack_t.LCM_FINGERPRINT);
    System.out.println("status_t " + tactus_lcm.status_t.LCM_FINGERPRINT);
    System.out.println("event_t " + tactus_lcm.event_t.LCM_FINGERPRINT);
    System.out.println("trajectory_t " + tactus_lcm.trajectory_t.LCM_FINGERPRINT);
    System.out.println("object_estimate_t " + tactus_lcm.object_estimate_t.LCM_FINGERPRINT);
    System.out.println("skill_t " + tactus_lcm.skill_t.LCM_FINGERPRINT);
    System.out.println("sim_truth_t " + tactus_lcm.sim_truth_t.LCM_FINGERPRINT);
    byte[] bytes = new FileInputStream(args[0]).readAllBytes();
    tactus_lcm.status_t s = new tactus_lcm.status_t(bytes);
    System.out.println("decoded " + s.tick + " " + s.joints[3][5] + " " + s.loop_overruns);
  }
}
