<?xml version="1.0" encoding="UTF-8"?>
<!--
  Poinsot DDS Security permissions for one identity (template; scripts/make-test-pki.sh fills it per role and signs
  it with the permissions CA). subject_name must be the identity certificate's subject in RFC 2253 order
  (openssl x509 -noout -subject -nameopt RFC2253). Anything not granted is denied.
-->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="@GRANT@">
      <subject_name>@SUBJECT@</subject_name>
      <validity>
        <not_before>@NOT_BEFORE@</not_before>
        <not_after>@NOT_AFTER@</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range><min>0</min><max>230</max></id_range>
        </domains>
@RULES@
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
