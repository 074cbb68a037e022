// Decodes orchard LCM traffic with the generated Java classes, the same way lcm-spy does
// (fingerprint -> class). Used by ctest to prove the jar matches what C++ publishes.
//   java DecodeCheck listen URL TIMEOUT_S   exit 0 once every orchard type has been decoded
//   java DecodeCheck log FILE [CHANNEL...]  decode every event; exit 1 on any failure or
//                                           when a listed channel is absent
package orchard_tools;

import java.io.DataInputStream;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.lang.reflect.Constructor;
import java.nio.ByteBuffer;
import java.util.Map;
import java.util.TreeMap;
import java.util.HashMap;
import lcm.lcm.LCM;
import lcm.lcm.LCMDataInputStream;
import lcm.lcm.LCMSubscriber;
import lcm.logging.Log;

public class DecodeCheck {
  static final String[] TYPES = {
    "chassis_state_t", "control_request_t", "controller_status_t", "drive_cmd_t", "gnss_fix_t",
    "grid_map_t", "mapper_status_t", "path_t", "plan_request_t", "planner_status_t",
    "point_cloud_t", "robot_pose_t", "tracking_t", "sim_clock_t", "sim_clock_ack_t",
    "path_chunk_t", "path_request_t"};

  final Map<Long, Class<?>> byFingerprint = new HashMap<>();

  DecodeCheck() throws Exception {
    for (String t : TYPES) {
      Class<?> c = Class.forName("orchard." + t);
      long fp = c.getField("LCM_FINGERPRINT").getLong(null);
      byFingerprint.put(fp, c);
    }
  }

  /** Returns the decoded object, or throws with the reason. */
  Object decode(byte[] data) throws Exception {
    if (data.length < 8) throw new IOException("message shorter than its fingerprint");
    long fp = ByteBuffer.wrap(data, 0, 8).getLong();
    Class<?> c = byFingerprint.get(fp);
    if (c == null) throw new IOException(String.format("unknown fingerprint %016x", fp));
    Constructor<?> ctor = c.getConstructor(byte[].class);
    return ctor.newInstance((Object) data);
  }

  static long utimeOf(Object o) throws Exception {
    return o.getClass().getField("utime").getLong(o);
  }

  public static void main(String[] args) throws Exception {
    if (args.length < 2) {
      System.err.println("usage: DecodeCheck listen URL TIMEOUT_S | log FILE [CHANNEL...]");
      System.exit(2);
    }
    DecodeCheck dc = new DecodeCheck();
    if (args[0].equals("listen")) System.exit(dc.listen(args[1], Double.parseDouble(args[2])));
    if (args[0].equals("log")) System.exit(dc.log(args));
    System.err.println("unknown mode " + args[0]);
    System.exit(2);
  }

  int listen(String url, double timeoutS) throws Exception {
    final Map<String, String> seen = new TreeMap<>();
    LCM lcm = new LCM(url);
    lcm.subscribeAll(new LCMSubscriber() {
      public void messageReceived(LCM l, String channel, LCMDataInputStream ins) {
        try {
          byte[] data = new byte[ins.available()];
          ins.readFully(data);
          Object o = decode(data);
          synchronized (seen) {
            if (!seen.containsKey(o.getClass().getSimpleName())) {
              String line = channel + " " + o.getClass().getName() + " utime=" + utimeOf(o);
              seen.put(o.getClass().getSimpleName(), line);
              System.out.println("decoded " + line);
            }
          }
        } catch (Exception e) {
          System.out.println("FAILED on " + channel + ": " + e);
        }
      }
    });
    long end = System.currentTimeMillis() + (long) (timeoutS * 1000);
    while (System.currentTimeMillis() < end) {
      synchronized (seen) {
        if (seen.size() == TYPES.length) break;
      }
      Thread.sleep(50);
    }
    lcm.close();
    System.out.println("decoded " + seen.size() + " of " + TYPES.length + " orchard types");
    return seen.size() == TYPES.length ? 0 : 1;
  }

  int log(String[] args) throws Exception {
    Log log = new Log(args[1], "r");
    Map<String, Integer> counts = new TreeMap<>();
    Map<String, String> types = new TreeMap<>();
    int failures = 0;
    while (true) {
      Log.Event ev;
      try {
        ev = log.readNext();
      } catch (java.io.EOFException e) {
        break;
      }
      if (ev.channel.equals("LCM_SELF_TEST")) continue;  // lcm's own loopback probe
      try {
        Object o = decode(ev.data);
        types.put(ev.channel, o.getClass().getSimpleName());
        counts.merge(ev.channel, 1, Integer::sum);
      } catch (Exception e) {
        ++failures;
        System.out.println("FAILED event " + ev.eventNumber + " on " + ev.channel + ": " + e);
      }
    }
    for (Map.Entry<String, Integer> e : counts.entrySet()) {
      System.out.println(e.getKey() + " " + types.get(e.getKey()) + " " + e.getValue());
    }
    int missing = 0;
    for (int i = 2; i < args.length; ++i) {
      if (!counts.containsKey(args[i])) {
        System.out.println("MISSING channel " + args[i]);
        ++missing;
      }
    }
    return failures == 0 && missing == 0 ? 0 : 1;
  }
}
