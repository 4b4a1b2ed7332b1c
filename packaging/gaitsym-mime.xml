<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- GaitSym model files: XML whose root element is GAITSYMODE. They end in .xml like any XML
     file, so they are told apart by their content: the root element, and the root's name near
     the start for the readers that look only at the first bytes. There is no glob: a *.xml glob
     of our own would send every XML file to content sniffing, and a look-up that trusts a
     single name match (GIO's and Qt's default for a .xml name) says application/xml. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-gaitsym+xml">
    <comment>GaitSym model</comment>
    <sub-class-of type="application/xml"/>
    <generic-icon name="text-xml"/>
    <root-XML namespaceURI="" localName="GAITSYMODE"/>
    <magic priority="80">
      <match type="string" value="&lt;GAITSYMODE" offset="0:8192"/>
    </magic>
  </mime-type>
</mime-info>
